# core: what every module shares (the parameter-error type, the cavity boundary structs,
# constants). Header-only, Eigen + std only; depends on nothing of the project.
add_library(pdamp_core INTERFACE)
add_library(pd::core ALIAS pdamp_core)
pdamp_module_include_root(pdamp_core core INTERFACE)
target_link_libraries(pdamp_core INTERFACE Eigen3::Eigen)
