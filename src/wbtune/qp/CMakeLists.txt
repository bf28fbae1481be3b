# Dense QP solver used by the whole-body controller (Goldfarb-Idnani dual active set).
wbtune_add_module(qp
  SOURCES qp_problem.cpp active_set_solver.cpp active_set_kkt.cpp dense_cholesky.cpp qp_io.cpp random_qp.cpp
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json wbtune_common)
