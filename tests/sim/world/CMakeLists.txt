wmr_add_test(terrain_surface_test terrain_surface_test.cc wmr::world)
