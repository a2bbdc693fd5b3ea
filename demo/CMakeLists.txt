# The renderer (avalon_render), the headless scenario runner (avalon-sim) and the docking demo
# (avalon-demo). The demo depends on the library, never the other way round.
add_subdirectory(render)
add_subdirectory(plots)
add_subdirectory(sim)
add_subdirectory(manoeuvre)
add_subdirectory(app)
add_subdirectory(dis_tool)
add_subdirectory(sweep)
