# Attacks on the binary (special files, concurrency, signals, full disk, tampered shards).
wmr_add_test(robustness_test robustness_test.cc)
add_dependencies(robustness_test wmrsim)
target_compile_features(robustness_test PRIVATE cxx_std_20)
