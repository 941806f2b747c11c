fahv_add_module(loop
  SOURCES run_config.cpp samples.cpp plant_process.cpp controller_process.cpp run_summary.cpp
          trace.cpp inprocess_runner.cpp
  DEPS fahv::model fahv::sim fahv::reference fahv::control fahv::synthesis fahv::config)
