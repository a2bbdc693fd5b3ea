# avalon_render: OpenGL 3.3 renderer with OSMesa (offscreen) and GLFW (window) backends.
