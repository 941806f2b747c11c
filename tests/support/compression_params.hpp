// Every MCAP chunk compression as a gtest value parameter, named in test names
// as the recorder's configuration names it ("zstd", "lz4", "none"). For
//   INSTANTIATE_TEST_SUITE_P(AllCompressions, Suite, kAllCompressions, compression_param_name);
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "fahv/recording/compression.hpp"

namespace fahv::testing {

inline const auto kAllCompressions = ::testing::Values(
    recording::Compression::zstd, recording::Compression::lz4, recording::Compression::none);

inline std::string compression_param_name(
    const ::testing::TestParamInfo<recording::Compression>& info) {
  return info.param == recording::Compression::none
             ? std::string("none")
             : std::string(recording::compression_name(info.param));
}

}  // namespace fahv::testing
