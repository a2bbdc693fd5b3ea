# avalon-dis: send a scripted DIS entity, or listen and print the entities on the network.
find_package(CLI11 REQUIRED)
add_executable(avalon-dis dis_tool_main.cc)
target_link_libraries(avalon-dis PRIVATE avalon::dis CLI11::CLI11)
avalon_set_warnings(avalon-dis)
install(TARGETS avalon-dis RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(AVALON_BUILD_TESTS)
  # Bad input gets a clear error naming the field, and a non-zero exit.
  add_test(NAME AvalonDis.RejectsABadAddressNamingTheField
    COMMAND avalon-dis send --destination 300.1.2.3 --duration 0.1)
  set_tests_properties(AvalonDis.RejectsABadAddressNamingTheField PROPERTIES
    PASS_REGULAR_EXPRESSION "destination: not a dotted IPv4 address")
  # A short scripted run on loopback exits cleanly.
  add_test(NAME AvalonDis.SendsAScriptedEntityOnLoopback
    COMMAND avalon-dis send --mode unicast --destination 127.0.0.1 --port 9 --duration 0.5)
endif()
