# gains: the controller gains file (schema fahvsim.gains/1), its reading and
# writing, content hashes, the provenance checks and the relations of the
# synthesis re-checked at load (gains_check). Everything at run time that needs
# the gains links this module, which needs no optimizer.
find_package(OpenSSL REQUIRED)
fahv_add_module(gains
  SOURCES gains_io.cpp gains_check.cpp file_hash.cpp provenance.cpp
  DEPS fahv::model fahv::config fahv::theorem1 Eigen3::Eigen OpenSSL::Crypto)
