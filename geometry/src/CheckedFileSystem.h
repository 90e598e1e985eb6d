#pragma once
// Files for assimp's exporters whose every write is checked: the exporters ignore what fwrite
// and fclose return, so a full disk or a size limit would leave a short file reported as
// written. The first failure is kept, naming the file and the reason.
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>

#include <string>

namespace plowshare::geometry::detail {

class CheckedFileSystem : public Assimp::IOSystem {
 public:
  bool Exists(const char* file) const override;
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override;
  void Close(Assimp::IOStream* stream) override;

  // Empty while every open, write and close succeeded.
  const std::string& failure() const { return failure_; }

 private:
  std::string failure_;
};

}  // namespace plowshare::geometry::detail
