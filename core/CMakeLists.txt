file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(msph_core STATIC ${core_sources})
target_link_libraries(msph_core PUBLIC msph_kernels tomlplusplus::tomlplusplus CLI11::CLI11 msph_hdf5)
msph_project_options(msph_core)
