# All dependencies are Debian 12 packages (scripts/install-deps.sh installs them); nothing is fetched.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(tomlplusplus 3.3 REQUIRED)
find_package(GSL 2.7 REQUIRED)
# NLopt's C++ target NLopt::nlopt_cxx has its own package directory on Debian (cmake/nlopt_cxx).
find_package(NLoptCxx NAMES nlopt_cxx CONFIGS NLoptConfig.cmake REQUIRED)
find_package(HDF5 1.10 REQUIRED COMPONENTS C)
# OpenMP (libgomp, part of g++): the threads of the force pass's pair loop (run.threads).
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(ADEM_TESTS)
  find_package(Catch2 2.13 REQUIRED)
endif()
