# avalon_set_warnings(target): the project's warning set, for the project's own targets only.
function(avalon_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()
