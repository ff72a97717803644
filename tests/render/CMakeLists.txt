wmr_add_test(frame_schedule_test frame_schedule_test.cc wmr::render)
wmr_add_test(scene_renderer_test scene_renderer_test.cc wmr::render)
wmr_add_test(frame_recorder_test frame_recorder_test.cc wmr::render)
