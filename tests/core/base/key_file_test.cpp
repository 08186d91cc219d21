#include "ssm/core/base/key_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace ssm::core {
namespace {

namespace fs = std::filesystem;

fs::path write_key(const std::string& name, const std::string& text, fs::perms p) {
  const fs::path f = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::ofstream(f) << text;
  fs::permissions(f, p);
  return f;
}

const std::string kHex = "000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f";

TEST(KeyFile, ParseAndFormatRoundTrip) {
  const auto k = parse_key_hex("# cell key\n" + kHex + "\n");
  ASSERT_TRUE(k);
  EXPECT_EQ((*k)[0], 0x00);
  EXPECT_EQ((*k)[31], 0x1f);
  EXPECT_EQ(format_key_hex(*k), kHex);
  EXPECT_FALSE(parse_key_hex(kHex.substr(2)));          // 62 digits
  EXPECT_FALSE(parse_key_hex("zz" + kHex.substr(2)));   // not hex
}

TEST(KeyFile, GroupOrOtherPermissionsAreRefused) {
  using fs::perms;
  EXPECT_FALSE(key_permissions_problem(perms::owner_read | perms::owner_write));
  EXPECT_FALSE(key_permissions_problem(perms::owner_read));
  const auto g = key_permissions_problem(perms::owner_read | perms::group_read);
  ASSERT_TRUE(g);
  EXPECT_NE(g->find("group"), std::string::npos);
  EXPECT_NE(g->find("chmod 600"), std::string::npos);
  const auto o = key_permissions_problem(perms::owner_read | perms::others_read);
  ASSERT_TRUE(o);
  EXPECT_NE(o->find("others"), std::string::npos);
}

TEST(KeyFile, LoadChecksPermissionsAndContentAndNamesTheFile) {
  using fs::perms;
  std::string error;
  const auto good = write_key("key_good", kHex + "\n", perms::owner_read | perms::owner_write);
  EXPECT_TRUE(load_key_file(good, error)) << error;

  const auto readable = write_key("key_readable", kHex + "\n", perms::owner_all | perms::others_read);
  EXPECT_FALSE(load_key_file(readable, error));
  EXPECT_NE(error.find(readable.string()), std::string::npos);
  EXPECT_NE(error.find("others"), std::string::npos);

  const auto bad = write_key("key_bad", "deadbeef\n", perms::owner_read | perms::owner_write);
  EXPECT_FALSE(load_key_file(bad, error));
  EXPECT_NE(error.find("64 hexadecimal digits"), std::string::npos);

  EXPECT_FALSE(load_key_file("/nonexistent/cell.key", error));
  EXPECT_NE(error.find("/nonexistent/cell.key"), std::string::npos);

  std::vector<std::string> errors;
  const auto keys = load_key_files({good, readable}, errors);
  EXPECT_EQ(keys.size(), 1u);
  EXPECT_EQ(errors.size(), 1u);
  for (const auto& f : {good, readable, bad}) fs::remove(f);
}

}  // namespace
}  // namespace ssm::core
