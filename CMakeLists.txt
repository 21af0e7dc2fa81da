cmake_minimum_required(VERSION 3.20)
project(msph VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

# HDF5 is linked statically where its static library is installed beside the shared one (Debian's
# libhdf5-dev ships both). Debian's shared libhdf5 needs libcurl and libcrypto for its S3 driver,
# which msph never uses; loading them and the 30 libraries they need costs 6.3 MiB of resident
# memory in every run (bench/README.md, "The fixed part"). The static library brings only the
# code msph calls. MSPH_STATIC_HDF5=OFF links the shared library.
option(MSPH_STATIC_HDF5 "Link HDF5 statically when its static library is installed" ON)
add_library(msph_hdf5 INTERFACE)
set(MSPH_HDF5_LINK "shared")
if(MSPH_STATIC_HDF5 AND HDF5_C_LIBRARY_hdf5 MATCHES "\\.so$")
  string(REGEX REPLACE "\\.so$" ".a" msph_hdf5_static "${HDF5_C_LIBRARY_hdf5}")
  if(EXISTS "${msph_hdf5_static}")
    set(MSPH_HDF5_LINK "static")
    target_include_directories(msph_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
    # the compression filters the library was built with (szip, zlib), then libdl and libm
    foreach(dep sz z)
      if(HDF5_C_LIBRARY_${dep})
        list(APPEND msph_hdf5_deps "${HDF5_C_LIBRARY_${dep}}")
      endif()
    endforeach()
    target_link_libraries(msph_hdf5 INTERFACE "${msph_hdf5_static}" ${msph_hdf5_deps} ${CMAKE_DL_LIBS} m)
  endif()
endif()
if(MSPH_HDF5_LINK STREQUAL "shared")
  target_link_libraries(msph_hdf5 INTERFACE HDF5::HDF5)
endif()
message(STATUS "msph: HDF5 linked ${MSPH_HDF5_LINK}")

# MSPH_FUZZ=ON (clang only): every target is instrumented for libFuzzer with AddressSanitizer and
# UndefinedBehaviorSanitizer, and tests/fuzz adds the scene_fuzz target (scripts/fuzz runs it).
option(MSPH_FUZZ "Build the libFuzzer scene target tests/fuzz/scene_fuzz (needs clang)" OFF)
set(MSPH_FUZZ_TARGET OFF)
if(MSPH_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(MSPH_FUZZ_TARGET ON)
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
  else()
    message(WARNING "MSPH_FUZZ=ON needs clang (configure with CXX=clang++ CC=clang); no fuzz target")
  endif()
endif()

# Warnings are errors on project code; third-party headers come in as SYSTEM includes.
function(msph_project_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()

add_library(msph_options INTERFACE)
target_include_directories(msph_options INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(msph_options INTERFACE MSPH_VERSION="${PROJECT_VERSION}"
                           MSPH_LIBRARY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/materials/library")
target_link_libraries(msph_options INTERFACE Eigen3::Eigen fmt::fmt OpenMP::OpenMP_CXX)

add_subdirectory(kernels)
add_subdirectory(core)
add_subdirectory(materials)
add_subdirectory(classic_sph)
add_subdirectory(msph)
add_subdirectory(verification)
add_subdirectory(apps)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
