% Sensor facts for tests/cli/pictures.sh: a detour at 1, a sign and a landmark at 2, a closed exit and a one-way road at 3.
blocked(1,straight).
sensed(1,intersection).
no_turn(2,right).
landmark(2,gas_station).
closed_exit(3,1).
sensed(3,roundabout).
one_way_against(3,left).
