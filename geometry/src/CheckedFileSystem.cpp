#include "CheckedFileSystem.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace plowshare::geometry::detail {
namespace {

class CheckedFile : public Assimp::IOStream {
 public:
  CheckedFile(std::FILE* file, std::string path, std::string& failure)
      : file_(file), path_(std::move(path)), failure_(failure) {}
  // Exporters delete their streams themselves as often as they close them.
  ~CheckedFile() override {
    if (std::fclose(file_) != 0) fail();
  }
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;

  size_t Read(void* buffer, size_t size, size_t count) override { return std::fread(buffer, size, count, file_); }
  size_t Write(const void* buffer, size_t size, size_t count) override {
    const size_t written = std::fwrite(buffer, size, count, file_);
    if (written != count) fail();
    return written;
  }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    const int whence = origin == aiOrigin_SET ? SEEK_SET : origin == aiOrigin_CUR ? SEEK_CUR : SEEK_END;
    return std::fseek(file_, long(offset), whence) == 0 ? aiReturn_SUCCESS : aiReturn_FAILURE;
  }
  size_t Tell() const override { return size_t(std::ftell(file_)); }
  size_t FileSize() const override {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path_, ec);
    return ec ? 0 : size_t(size);
  }
  void Flush() override {
    if (std::fflush(file_) != 0) fail();
  }

 private:
  void fail() {
    if (failure_.empty()) failure_ = path_ + ": " + std::strerror(errno);
  }
  std::FILE* file_;
  std::string path_;
  std::string& failure_;
};

}  // namespace

bool CheckedFileSystem::Exists(const char* file) const {
  std::error_code ec;
  return std::filesystem::exists(file, ec);
}

Assimp::IOStream* CheckedFileSystem::Open(const char* file, const char* mode) {
  std::FILE* f = std::fopen(file, mode);
  if (!f) {
    if (failure_.empty()) failure_ = std::string(file) + ": cannot open (" + std::strerror(errno) + ")";
    return nullptr;
  }
  return new CheckedFile(f, file, failure_);
}

void CheckedFileSystem::Close(Assimp::IOStream* stream) { delete stream; }

}  // namespace plowshare::geometry::detail
