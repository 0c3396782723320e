# fem/solid: the deal.II solid cantilever (docs/design.md section 3). deal.II, PETSc and SLEPc are
# confined to solid_discretization.cc and solid_eigensolver.cc; the rest is Eigen.
add_library(pdamp_fem_solid
  solid_geometry.cc
  solid_discretization.cc
  solid_eigensolver.cc
  mode_classification.cc
  solid_explicit_structure.cc
  solid_model.cc
  solid_factory.cc
)
add_library(pd::fem_solid ALIAS pdamp_fem_solid)
target_link_libraries(pdamp_fem_solid PUBLIC pd::fem PRIVATE pdamp_dealii pdamp_warnings)
