cmake_minimum_required(VERSION 3.25)
# Fails if a doc or a comment cites a repository file that is not in the repository (run as a
# ctest): the repository must be complete on its own. Checked in every tracked text file:
# - Markdown links [text](path) that are not URLs, resolved from the linking file's folder;
# - paths that start at a top-level folder (plugin/, demo/, docs/, assets/, tests/, tools/, cmake/,
#   scripts/), resolved from the repository root (a path with a wildcard or a placeholder is
#   checked up to it);
# - bare Markdown file names (a notes file kept elsewhere), which must name a tracked file;
# - anything under /work/ or shared/reference/, which a clone does not have.
execute_process(COMMAND git ls-files -- *.md *.h *.cc *.toml *.txt *.cmake *.in *.js scripts .ci
                WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE files RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "git ls-files failed: not a git checkout?")
endif()
string(REPLACE "\n" ";" files "${files}")
list(FILTER files EXCLUDE REGEX "^$")
list(REMOVE_DUPLICATES files)

set(names)
foreach(file IN LISTS files)
  get_filename_component(name "${file}" NAME)
  list(APPEND names "${name}")
endforeach()

set(dead)
set(path_chars "A-Za-z0-9_./-")
foreach(file IN LISTS files)
  if(file STREQUAL "cmake/CheckDocLinks.cmake")
    continue()  # its comments show the patterns themselves
  endif()
  file(READ "${SOURCE_DIR}/${file}" text)
  # CMake lists split at ';' and group at brackets: take them out of the text first.
  string(REPLACE ";" " " text "${text}")
  string(REPLACE "[" "{" text "${text}")
  string(REPLACE "]" "}" text "${text}")
  get_filename_component(dir "${file}" DIRECTORY)
  # Markdown links (in Markdown files).
  set(links)
  if(file MATCHES "\\.md$")
    string(REGEX MATCHALL "\\}\\([^)# ]+" links "${text}")
  endif()
  foreach(link IN LISTS links)
    string(SUBSTRING "${link}" 2 -1 target)
    if(target MATCHES "^[a-z]+:" OR target MATCHES "^/")
      continue()
    endif()
    if(NOT EXISTS "${SOURCE_DIR}/${dir}/${target}")
      list(APPEND dead "${file}: link (${target})")
    endif()
  endforeach()
  # Paths from the repository root.
  string(REGEX MATCHALL "(^|[^${path_chars}])(plugin|demo|docs|assets|tests|tools|cmake|scripts)/[${path_chars}]*"
         paths "${text}")
  foreach(path IN LISTS paths)
    string(REGEX REPLACE "^[^${path_chars}]" "" path "${path}")
    string(REGEX REPLACE "[./-]+$" "" path "${path}")
    if(NOT EXISTS "${SOURCE_DIR}/${path}")
      list(APPEND dead "${file}: ${path}")
    endif()
  endforeach()
  # Bare Markdown file names.
  string(REGEX MATCHALL "[A-Za-z0-9_-]+\\.md" mds "${text}")
  foreach(md IN LISTS mds)
    if(NOT md IN_LIST names)
      list(APPEND dead "${file}: ${md}")
    endif()
  endforeach()
  # Outside the repository.
  if(text MATCHES "(/work/|shared/reference)")
    list(APPEND dead "${file}: ${CMAKE_MATCH_1}...")
  endif()
endforeach()

list(REMOVE_DUPLICATES dead)
if(dead)
  list(JOIN dead "\n  " out)
  message(FATAL_ERROR "docs or comments cite files that are not in the repository:\n  ${out}")
endif()
