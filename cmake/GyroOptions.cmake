# Project-wide compile options, applied through the gyro_options interface target.
add_library(gyro_options INTERFACE)
target_compile_options(gyro_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unknown-pragmas)
# sqrt without errno: lets the LES kernels vectorize (errno is never read here)
target_compile_options(gyro_options INTERFACE -fno-math-errno)
if(GYRO_WERROR)
  target_compile_options(gyro_options INTERFACE -Werror)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 reports its own AVX-512 intrinsics (`__m512d __Y = __Y;` in avx512fintrin.h, inlined
    # into Eigen reductions at -O1 -march=native) as maybe-uninitialized — and, inlined into Eigen's
    # EigenSolver with the sanitizers on, as uninitialized — and std::string concatenation as
    # -Wrestrict (GCC bug 105329): false positives in system headers. They stay warnings under GCC;
    # the clang builds (offload-host) keep -Wuninitialized an error for the project's own code.
    target_compile_options(gyro_options INTERFACE -Wno-error=maybe-uninitialized -Wno-error=uninitialized
                                                  -Wno-error=restrict)
  endif()
endif()
if(GYRO_NATIVE)
  target_compile_options(gyro_options INTERFACE -march=native)
endif()
if(GYRO_SANITIZE)
  # UBSan without its null, alignment and vptr checks: those three cost more than half of the
  # sanitized compile (scenarios/simulation.cpp: 67 s with them, 30 s without, GCC 12 -O1 -g). A
  # null dereference is still reported by ASan (SEGV with the stack); x86-64 tolerates unaligned
  # loads and the binary readers (core/archive.hpp, render/vtk.cpp) copy bytes with memcpy; vptr
  # checks only dynamic casts and calls through polymorphic types, of which there is one (Polar).
  set(_gyro_san -fsanitize=address,undefined -fno-sanitize=null,alignment,vptr)
  target_compile_options(gyro_options INTERFACE ${_gyro_san} -fno-omit-frame-pointer)
  target_link_options(gyro_options INTERFACE ${_gyro_san})
endif()
if(GYRO_FUZZ)
  # every library instrumented for coverage and checked by the sanitizers; the fuzz executables add
  # libFuzzer's main (tests/CMakeLists.txt)
  target_compile_options(gyro_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_link_options(gyro_options INTERFACE -fsanitize=address,undefined)
endif()
if(GYRO_OFFLOAD)
  # Offload compilers see the same source; GYRO_OFFLOAD switches the default backend to Device.
  target_compile_definitions(gyro_options INTERFACE GYRO_OFFLOAD=1)
  separate_arguments(_gyro_off UNIX_COMMAND "${GYRO_OFFLOAD_FLAGS}")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # clang compiles a file twice under -fopenmp-targets (host, then device), whether or not it holds a
    # target region; only the files named by gyro_offload_sources() hold any (the solver's device
    # instantiations and the backend's test: every other file reaches the device through them), so
    # only they get the flags. tools/check-offload-objects.sh fails CI if another object has a target
    # region (clang then compiles it for the host alone: __kmpc_fork_teams without an offload entry).
    set(GYRO_OFFLOAD_COMPILE_OPTIONS ${_gyro_off} CACHE INTERNAL "")
  else()
    # GCC streams only the target regions for its offload compilers: every file may have the flags
    target_compile_options(gyro_options INTERFACE ${_gyro_off})
  endif()
  # the offload link step needs the OpenMP flag itself, not only the runtime library
  separate_arguments(_gyro_omp UNIX_COMMAND "${OpenMP_CXX_FLAGS}")
  if(GYRO_OFFLOAD_LINKS)
    # GCC's objects hold the offload IR for every target; the target list given at the link picks
    # the offload compilers that run there (and two -foffload lists add up). Each benchmark link
    # then builds one target's device code, and the two cores run the two links side by side: in
    # one link, nvptx and amdgcn had run one after the other, 540 s of the GPU stage's 633 s in CI.
    target_link_options(gyro_options INTERFACE ${_gyro_omp})
  else()
    target_link_options(gyro_options INTERFACE ${_gyro_omp} ${_gyro_off})
  endif()
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT GYRO_OFFLOAD)
  # With gcc-12-offload-nvptx/amdgcn installed, plain -fopenmp would also build every target region
  # for the GPUs; the host build wants host code only.
  target_compile_options(gyro_options INTERFACE -foffload=disable)
  target_link_options(gyro_options INTERFACE -foffload=disable)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # clang reports `omp simd` loops it did not vectorize as warnings; the offload-host build is for
  # correctness (GCC's release build is the one tuned and checked with -fopt-info-vec).
  target_compile_options(gyro_options INTERFACE -Wno-pass-failed)
endif()

# gyro_offload_sources(FILE...): the files, in the calling directory, that hold OpenMP target regions
# (see GYRO_OFFLOAD above): under clang only they are compiled with the offload flags.
function(gyro_offload_sources)
  if(GYRO_OFFLOAD_COMPILE_OPTIONS)
    # compiled with other flags than their target's precompiled header (tests/CMakeLists.txt)
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS "${GYRO_OFFLOAD_COMPILE_OPTIONS}"
                                                   SKIP_PRECOMPILE_HEADERS ON)
  endif()
endfunction()
