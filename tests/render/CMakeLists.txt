# Golden-image and window tests of the renderer.
