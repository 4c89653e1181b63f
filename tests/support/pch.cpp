// tests/support/pch.cpp — the translation unit that builds the test executables' precompiled header
// (gyro_test_pch in tests/CMakeLists.txt); it has no code of its own.
