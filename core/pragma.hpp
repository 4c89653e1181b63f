#pragma once
/// core/pragma.hpp — portable loop pragmas. Full unrolling of the population loops matters: without
/// it GCC turns the 19 population streams into gathers and the kernel runs at a third of the speed
/// (measured, DESIGN.md §4).
#if defined(__clang__)
#define GYRO_UNROLL _Pragma("unroll")
#elif defined(__GNUC__)
#define GYRO_UNROLL _Pragma("GCC unroll 32")
#else
#define GYRO_UNROLL
#endif
