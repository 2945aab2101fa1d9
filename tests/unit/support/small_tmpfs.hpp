#pragma once
// A small filesystem of its own for tests of full disks and read-only folders: a tmpfs mounted on
// a fresh folder, unmounted when the object goes. Mounting needs root (CAP_SYS_ADMIN); where it
// is refused, mounted() is false and the test skips.
#include <sys/mount.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace meniscus::test_support {

class SmallTmpfs {
 public:
  // `options` as mount(8) takes them: "size=64k", "ro,size=64k".
  SmallTmpfs(const std::filesystem::path& dir, const std::string& options) : dir_(dir) {
    std::filesystem::create_directories(dir_);
    const bool read_only = options.starts_with("ro,");
    const std::string data = read_only ? options.substr(3) : options;
    mounted_ =
        ::mount("tmpfs", dir_.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, data.c_str()) == 0;
  }
  ~SmallTmpfs() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  SmallTmpfs(const SmallTmpfs&) = delete;
  SmallTmpfs& operator=(const SmallTmpfs&) = delete;

  bool mounted() const { return mounted_; }
  const std::filesystem::path& path() const { return dir_; }

  // Fills the filesystem with one file until the disk is full.
  void fill() const {
    std::ofstream filler(dir_ / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (filler.write(block.data(), static_cast<std::streamsize>(block.size()))) {
    }
  }

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
};

}  // namespace meniscus::test_support
