#pragma once
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace fahv::recording::testing {

inline std::filesystem::path unit_dir(const std::string& name) {
  std::random_device rd;
  const auto d = std::filesystem::temp_directory_path() /
                 ("fahv_rec_unit_" + name + "_" + std::to_string(rd() % 1000000));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::vector<std::byte> payload(std::size_t n, unsigned seed) {
  std::vector<std::byte> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::byte>((i * 37 + seed * 11) & 0xFF);
  if (n >= 4) {  // a cdr-looking encapsulation header
    v[0] = std::byte{0};
    v[1] = std::byte{1};
    v[2] = v[3] = std::byte{0};
  }
  return v;
}

}  // namespace fahv::recording::testing
