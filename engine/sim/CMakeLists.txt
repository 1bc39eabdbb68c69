# engine/sim: targets are added here (see cmake/felis_helpers.cmake for felis_library / felis_test).
