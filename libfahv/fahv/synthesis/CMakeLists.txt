# synthesis: trim (Ipopt), linearization, LQR reference model (SLICOT sb02od),
# Theorem 1 LMI (CSDP), controller gains and the gains file (method.md §3-6).
find_package(OpenSSL REQUIRED)
fahv_add_module(synthesis
  SOURCES design_config.cpp trim.cpp linear_system.cpp lqr.cpp reference_model.cpp
          lmi.cpp gains_io.cpp file_hash.cpp pipeline.cpp report.cpp
  DEPS fahv::model fahv::config Eigen3::Eigen PkgConfig::IPOPT fahv_csdp fahv_slicot
       OpenSSL::Crypto)
