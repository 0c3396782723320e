# dem: particles, contact laws, walls, neighbour search, integration. Eigen + std only.

# Header-only pieces every module may see: parameter rejection and the coupling boundary
# structs (std + Eigen only; no DEM code).
add_library(pdamp_interface INTERFACE)
target_include_directories(pdamp_interface INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(pdamp_interface INTERFACE Eigen3::Eigen)

add_library(pdamp_dem
  parameters.cc
)
add_library(pd::dem ALIAS pdamp_dem)
target_include_directories(pdamp_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pdamp_dem PUBLIC Eigen3::Eigen pdamp_interface PRIVATE pdamp_warnings)
