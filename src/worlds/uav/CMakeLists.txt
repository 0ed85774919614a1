# Layer 3: the UAV world (terrain, FCL threats, J1..J4, the paper's cost).
find_package(yaml-cpp REQUIRED)   # libyaml-cpp-dev: world files (line numbers in errors)

ompl_mcoa_layer(ompl_mcoa_uav
  Terrain.cpp
  World.cpp
  PaperCost.cpp
  PaperCostKernels.cpp
  Threats.cpp
  UavProblem.cpp
  WorldFile.cpp
  UavScenario.cpp
)
target_link_libraries(ompl_mcoa_uav PUBLIC ompl_mcoa_planners ompl_mcoa_optim ompl_mcoa_ompl fcl Eigen3::Eigen nlohmann_json::nlohmann_json
                      ompl_mcoa_images PRIVATE yaml-cpp)

# The paper's cost, vectorised with xsimd (libxsimd-dev, header-only: a build dependency only):
# one kernel per instruction set, each source compiled with its own flags and chosen at run time
# (PaperCost::bestKernel), so the library still runs on any x86-64. Elsewhere: the scalar code.
find_package(xsimd 8 QUIET)
if(xsimd_FOUND AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_sources(ompl_mcoa_uav PRIVATE PaperCostAvx2.cpp PaperCostAvx512.cpp)
  # (GCC 12's own AVX-512 headers and the kernels' fixed-size lane arrays trip -Wmaybe-uninitialized.)
  set(_gcc_quiet "$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized;-Wno-uninitialized>")
  set_source_files_properties(PaperCostAvx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;${_gcc_quiet}")
  set_source_files_properties(PaperCostAvx512.cpp PROPERTIES COMPILE_OPTIONS
    "-mavx2;-mfma;-mavx512f;-mavx512cd;-mavx512dq;-mavx512bw;-mavx512vl;${_gcc_quiet}")
  target_compile_definitions(ompl_mcoa_uav PRIVATE OMPL_MCOA_HAVE_XSIMD_KERNELS=1)
  target_include_directories(ompl_mcoa_uav SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
else()
  message(STATUS "ompl_mcoa: xsimd not found or not x86-64: the paper's cost runs its scalar code")
endif()
