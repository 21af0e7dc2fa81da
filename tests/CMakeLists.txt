# One Boost.Test executable per tests/test_*.cpp, each registered with ctest. Their time limit is
# MSPH_TEST_TIMEOUT seconds (600; the sanitizer preset raises it: instrumented runs are slower).
set(MSPH_TEST_TIMEOUT 600 CACHE STRING "ctest time limit of each Boost.Test suite, s")
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE msph_app Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
                             MSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             MSPH_EXECUTABLE="$<TARGET_FILE:msph>")
  add_dependencies(${name} msph)
  msph_project_options(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${MSPH_TEST_TIMEOUT} ENVIRONMENT "OMP_NUM_THREADS=1")
endforeach()

# ParaView opens the XDMF output: checked where ParaView's pvbatch is installed (Debian packages
# paraview and python3-paraview), not registered otherwise.
find_program(MSPH_PVBATCH pvbatch)
if(MSPH_PVBATCH)
  add_test(NAME paraview_opens_xdmf
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview_xdmf.sh $<TARGET_FILE:msph> ${PROJECT_SOURCE_DIR} ${MSPH_PVBATCH})
  set_tests_properties(paraview_opens_xdmf PROPERTIES TIMEOUT 300)
else()
  message(STATUS "pvbatch not found: the ParaView XDMF check is not registered")
endif()

# msph verify at its quick level (every case with a quick run; minutes on 2 cores). Its report
# lands in the build tree: build/verify_quick/verify_report.md.
add_test(NAME verify_quick
         COMMAND msph verify --all --level quick --jobs 1 --out ${CMAKE_BINARY_DIR}/verify_quick)
if(MSPH_TEST_TIMEOUT GREATER 900)
  set_tests_properties(verify_quick PROPERTIES TIMEOUT ${MSPH_TEST_TIMEOUT})
else()
  set_tests_properties(verify_quick PROPERTIES TIMEOUT 900)
endif()

# Every example scene passes msph check; docs/scenes.md matches msph scene-reference.
add_test(NAME scene_reference_current
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_example_scenes.sh $<TARGET_FILE:msph> ${PROJECT_SOURCE_DIR})
set_tests_properties(scene_reference_current PROPERTIES TIMEOUT 300)

# cmake --install into a temporary prefix, then the installed msph runs with its installed data.
add_test(NAME install_prefix COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install_prefix PROPERTIES TIMEOUT 300)

# verification/common/msph_results.py reads a 20-step 1D bar run: snapshot mass against the
# scene's body mass, energies against summary.json, snapshot count and times (skipped, exit 77,
# where /usr/bin/python3 lacks numpy or h5py).
add_test(NAME results_reader
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/results_reader.sh $<TARGET_FILE:msph> ${PROJECT_SOURCE_DIR})
set_tests_properties(results_reader PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# verification/glass_impact/dt_table.py --front-speed: the least-squares front speed on constructed
# snapshot measures (a radius growing at exactly 2 km/s).
add_test(NAME dt_table_front_speed COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_dt_table.py ${PROJECT_SOURCE_DIR})
set_tests_properties(dt_table_front_speed PROPERTIES TIMEOUT 60)

# verification/glass_impact/ensemble_table.py: mean, sample standard deviation and range of
# constructed runs' diameters (closed-form values), a non-perforated run left out of D_c.
add_test(NAME ensemble_table_statistics
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_ensemble_table.py ${PROJECT_SOURCE_DIR})
set_tests_properties(ensemble_table_statistics PROPERTIES TIMEOUT 60)

# verification/glass_impact/contact_force.py: the planar contact pressure fitted back from a
# constructed sphere momentum history (closed form), and exit 2 without the body columns.
add_test(NAME contact_force_fit
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_contact_force.py ${PROJECT_SOURCE_DIR})
set_tests_properties(contact_force_fit PROPERTIES TIMEOUT 60)

# verification/common/render_damage.py renders a run's damage to PNG through pvbatch (registered
# where pvbatch is; skipped, exit 77, with neither $DISPLAY nor xvfb-run).
if(MSPH_PVBATCH)
  add_test(NAME paraview_render_damage
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_damage_png.sh $<TARGET_FILE:msph> ${PROJECT_SOURCE_DIR} ${MSPH_PVBATCH})
  set_tests_properties(paraview_render_damage PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
else()
  message(STATUS "pvbatch not found: the ParaView render check is not registered")
endif()

# Bad input: every scene file and command line of tests/bad_input/cases.txt gives one line on
# stderr and exit status 2 (no crash, no hang, no summary.json).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME bad_input_corpus
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/run_cases.py $<TARGET_FILE:msph>
                 ${CMAKE_CURRENT_SOURCE_DIR}/bad_input)
set_tests_properties(bad_input_corpus PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=1")

# The scene fuzz target (libFuzzer with MSPH_FUZZ=ON and clang) and the replay of saved inputs.
add_subdirectory(fuzz)
