# synthesis: trim (Ipopt), linearization, LQR reference model (SLICOT sb02od),
# Theorem 1 LMI (CSDP) and the controller gains (method.md §3-6). Offline only:
# synthesis_tool, its tests and benchmarks link it; no node does.
fahv_add_module(synthesis
  SOURCES design_config.cpp trim.cpp linear_system.cpp lqr.cpp reference_model.cpp
          lmi.cpp integral_design.cpp pipeline.cpp report.cpp
  DEPS fahv::gains fahv::theorem1 fahv::model fahv::config Eigen3::Eigen PkgConfig::IPOPT fahv_csdp fahv_slicot)
