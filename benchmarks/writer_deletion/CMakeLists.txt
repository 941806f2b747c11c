# bench_writer_deletion: how often deleting a reliable Fast DDS writer hangs
# after a matched reader left (Fast DDS 2.9 lacks eProsima/Fast-DDS PR #4076),
# per heartbeat period, history and whether the writer first waits for
# acknowledgements. Needs Fast DDS (always found: the build requires it).
if(fastrtps_FOUND)
  add_executable(bench_writer_deletion bench_writer_deletion.cpp)
  target_link_libraries(bench_writer_deletion PRIVATE fahv::transport fahv_msgs fahv_cli11
    fahv_warnings)
  # A smoke test (one trial of one cell): the program runs and prints its
  # table. Not a measurement: the numbers are in README.md ("Faults and hangs").
  add_test(NAME WriterDeletionBench.OneTrialPrintsItsTable
    COMMAND bench_writer_deletion --trials 1 --heartbeat-ms 20 --history keep_all
            --wait-acks yes --domain 218)
  set_tests_properties(WriterDeletionBench.OneTrialPrintsItsTable PROPERTIES
    LABELS integration TIMEOUT 60
    PASS_REGULAR_EXPRESSION "\\| 20 \\| KEEP_ALL \\| reader deleted \\| yes \\| 1 \\| 0 \\| 1 \\| [01] \\| [0-9.]+ \\| [0-9.]+ \\|")
endif()
