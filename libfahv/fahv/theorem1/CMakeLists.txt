# theorem1: Theorem 1 of Hu et al. 2012 as a check in double precision (the
# Schur-form LMI and X of Eq. 19, pure Eigen). The synthesis verifies its
# solutions with it; every reader of a gains file re-checks the file's own P.
fahv_add_module(theorem1 SOURCES theorem1.cpp DEPS Eigen3::Eigen)
