add_executable(scan_tests scanner_test.cpp)
target_link_libraries(scan_tests PRIVATE imp_scan GTest::gtest_main)
gtest_discover_tests(scan_tests)
