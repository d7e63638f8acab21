sensed(2,roundabout).
landmark(1,bus_stop).
blocked(1,straight).
