# avalon-manoeuvre: standard manoeuvres (turning circle, zig-zag, straight-line speed) for a vehicle file.
