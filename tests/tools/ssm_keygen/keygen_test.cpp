// ssm_keygen: key files are owner-only, parse as keys, differ, and are never
// overwritten without --force. Both the library and the real binary.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "key_gen.hpp"
#include "ssm/core/base/key_file.hpp"
#include "logger/test_util.hpp"

namespace ssm::keygen {
namespace {

std::filesystem::perms mode_of(const std::filesystem::path& p) {
  return std::filesystem::status(p).permissions() & std::filesystem::perms::mask;
}
std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(KeyGen, WritesAnOwnerOnlyFileThatLoadsAsAKey) {
  testing::TempDir dir;
  const auto file = dir / "cell.key";
  const ::mode_t old_umask = ::umask(0);  // a permissive umask must not widen the mode
  const auto error = write_key_file(file, random_key(), false);
  ::umask(old_umask);
  ASSERT_FALSE(error) << *error;
  EXPECT_EQ(mode_of(file), std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  const std::string text = text_of(file);
  ASSERT_EQ(text.size(), 65u);  // 64 hex digits and a newline
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find_first_not_of("0123456789abcdef"), 64u);
  std::string load_error;
  const auto key = core::load_key_file(file, load_error);
  ASSERT_TRUE(key) << load_error;
  EXPECT_EQ(core::format_key_hex(*key) + "\n", text);
}

TEST(KeyGen, WritesTheGivenKeyExactly) {
  testing::TempDir dir;
  core::AuthKey key{};
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<uint8_t>(i * 9);
  ASSERT_FALSE(write_key_file(dir / "k.key", key, false));
  // Bytes 0, 9, 18, 27, ... 279 mod 256 = 23: written as lower-case hex pairs.
  const std::string text = text_of(dir / "k.key");
  EXPECT_EQ(text.substr(0, 10), "0009121b24");
  EXPECT_EQ(text.substr(62), "17\n");
}

TEST(KeyGen, TwoKeysDiffer) {
  // 256 random bits twice: equal only if the generator is broken.
  EXPECT_NE(random_key(), random_key());
  EXPECT_NE(random_key(), core::AuthKey{});
}

TEST(KeyGen, RefusesAnExistingFileUnlessForced) {
  testing::TempDir dir;
  const auto file = dir / "cell.key";
  std::ofstream(file) << "keep me\n";
  const auto error = write_key_file(file, random_key(), false);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("cell.key' exists; refusing to overwrite it"), std::string::npos) << *error;
  EXPECT_EQ(text_of(file), "keep me\n");
  // --force replaces it, and the new file is owner-only whatever the old mode was.
  std::filesystem::permissions(file, std::filesystem::perms::all);
  ASSERT_FALSE(write_key_file(file, random_key(), true));
  EXPECT_EQ(mode_of(file), std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  std::string load_error;
  EXPECT_TRUE(core::load_key_file(file, load_error)) << load_error;
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);  // no temporary left
}

// The real binary: two runs give two different keys, a third is refused.
TEST(KeyGen, Binary) {
  testing::TempDir dir;
  const std::string bin = SSM_KEYGEN_BIN;
  const auto run = [&](const std::string& args) {
    const int status = std::system((bin + " " + args + " 2>" + (dir / "err").string()).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  ASSERT_EQ(run((dir / "a.key").string()), 0);
  ASSERT_EQ(run((dir / "b.key").string()), 0);
  EXPECT_EQ(mode_of(dir / "a.key"), std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  std::string e1, e2;
  const auto a = core::load_key_file(dir / "a.key", e1), b = core::load_key_file(dir / "b.key", e2);
  ASSERT_TRUE(a && b) << e1 << e2;
  EXPECT_NE(*a, *b);
  const std::string before = text_of(dir / "a.key");
  EXPECT_EQ(run((dir / "a.key").string()), 1);
  EXPECT_NE(text_of(dir / "err").find("refusing to overwrite"), std::string::npos) << text_of(dir / "err");
  EXPECT_EQ(text_of(dir / "a.key"), before);
  EXPECT_EQ(run((dir / "a.key").string() + " --force"), 0);
  EXPECT_NE(text_of(dir / "a.key"), before);
  EXPECT_EQ(run("--help >/dev/null"), 0);
}

}  // namespace
}  // namespace ssm::keygen
