# The front end: scene assembly and commands (library, shared with the tests) and the msph executable.
add_library(msph_app STATIC scene_builder.cpp commands.cpp restart_rules.cpp data_paths.cpp verification_case.cpp verify_command.cpp scene_reference.cpp child_runs.cpp sweep_command.cpp)
target_link_libraries(msph_app PUBLIC msph_verification CLI11::CLI11)
target_compile_definitions(msph_app PRIVATE MSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
msph_project_options(msph_app)

add_executable(msph msph_main.cpp)
target_link_libraries(msph PRIVATE msph_app)
msph_project_options(msph)

add_executable(msph_material_curves material_curves.cpp)
target_link_libraries(msph_material_curves PRIVATE msph_app)
msph_project_options(msph_material_curves)

add_executable(msph_convergence msph_convergence.cpp)
target_link_libraries(msph_convergence PRIVATE msph_app)
msph_project_options(msph_convergence)

add_executable(msph_collocation msph_collocation.cpp)
target_link_libraries(msph_collocation PRIVATE msph_app)
msph_project_options(msph_collocation)

# cmake --install: the executable in PREFIX/bin, its data (material library, verification cases
# and example scenes, the scene-key descriptions) in PREFIX/share/msph, where data_paths.cpp
# finds it relative to the executable.
install(TARGETS msph RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/materials/library DESTINATION share/msph/materials)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/verification DESTINATION share/msph
        FILES_MATCHING PATTERN "*.toml" PATTERN "*.md" PATTERN "*.py" PATTERN "*.sh" PATTERN "*.csv")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs DESTINATION share/msph)
