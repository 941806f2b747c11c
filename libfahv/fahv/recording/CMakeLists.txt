# recording: MCAP (ros2 profile) writer and reader, the ros2msg schema builder and
# parser, the CDR decoder that fahv_bag uses to export CSV and the single-field
# readers the recorder uses (stamp, PlantState.status), RIHS01 type hashes and the
# rosbag2 bag metadata (Jazzy), and the recorder's check of its sources
# (source_check.hpp). No Fast DDS here.
find_package(OpenSSL REQUIRED)
find_package(ZLIB REQUIRED)  # crc32(): the CRC-32 of MCAP records
fahv_add_module(recording
  SOURCES
    crc32.cpp
    compression.cpp
    mcap_writer.cpp
    mcap_reader.cpp
    msg_schema.cpp
    msg_definition.cpp
    cdr_decoder.cpp
    cdr_fields.cpp
    type_hash.cpp
    rosbag2_metadata.cpp
    source_check.cpp
  DEPS PkgConfig::ZSTD PkgConfig::LZ4
  PRIVATE_DEPS OpenSSL::Crypto ZLIB::ZLIB ${FAHV_YAML_TARGET} fahv::config)
# The repository's idl/ folder (three levels up from this module).
get_filename_component(fahv_idl_dir ${CMAKE_CURRENT_SOURCE_DIR}/../../../idl ABSOLUTE)
target_compile_definitions(fahv_recording PRIVATE FAHV_IDL_DIR="${fahv_idl_dir}")
