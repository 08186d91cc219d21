#include "ssm/common/process_memory.hpp"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace ssm::common {
namespace {

TEST(ProcessMemory, LargeBlocksComeFromTheHeapAndTheHeapIsNotGivenBack) {
  const ProcessMemory m = prepare_process_memory(false);
  if (!m.heap_kept) GTEST_SKIP() << "this allocator ignores mallopt (a sanitizer build)";
  EXPECT_FALSE(m.locked);
  // 8 MiB: glibc would serve it with mmap (threshold 128 KiB .. 32 MiB) and
  // return it with munmap; kept, it extends the heap and stays there.
  constexpr std::size_t kBytes = 8u << 20;
  const auto* top_before = static_cast<char*>(::sbrk(0));
  auto* p = static_cast<char*>(std::malloc(kBytes));
  ASSERT_NE(p, nullptr);
  std::memset(p, 1, kBytes);
  const auto* top_allocated = static_cast<char*>(::sbrk(0));
  EXPECT_GE(top_allocated - top_before, static_cast<std::ptrdiff_t>(kBytes));
  std::free(p);
  EXPECT_EQ(static_cast<char*>(::sbrk(0)), top_allocated);
}

TEST(ProcessMemory, LockingEitherLocksOrSaysWhyNot) {
  const ProcessMemory m = prepare_process_memory(true);
  if (m.locked) {
    EXPECT_TRUE(m.lock_error.empty());
    ::munlockall();
  } else {
    EXPECT_NE(m.lock_error.find("mlockall"), std::string::npos) << m.lock_error;
  }
}

}  // namespace
}  // namespace ssm::common
