# Layer 4: demos.
add_executable(mcoa_demo mcoa_demo.cpp)
target_link_libraries(mcoa_demo PRIVATE ompl_mcoa ompl_mcoa_warnings)
