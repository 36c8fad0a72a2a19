#include "sim/util/fs.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "sim/util/error.hpp"

#ifndef BRDF_BUILD_DIR
#error "BRDF_BUILD_DIR: the build tree, home of the default cache"
#endif

namespace brdf::util {

std::string cache_root() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg != nullptr && *xdg != '\0') return std::string(xdg) + "/brdfsim";
  return std::string(BRDF_BUILD_DIR) + "/cache";
}

std::string read_file(const std::string& path) {
  // stdio rather than ifstream: a directory opens fine and then reads as empty through a
  // filebuf, with no error to see; fread reports EISDIR (or EIO) through ferror.
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError("cannot read '" + path + "': " + std::strerror(errno));
  std::string out;
  char buf[1 << 16];
  for (std::size_t k; (k = std::fread(buf, 1, sizeof buf, f.get())) > 0;) out.append(buf, k);
  if (std::ferror(f.get())) throw InputError("cannot read '" + path + "': " + std::strerror(errno));
  return out;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write '" + path + "': " + std::strerror(errno));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError("cannot write '" + path + "': write failed");
    }
  }
  replace_file(tmp, path);
}

void replace_file(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError("cannot write '" + path + "': " + why);
  }
}

void check_writable(const std::string& path) {
  const std::string probe = path + ".probe." + std::to_string(::getpid());
  std::ofstream out(probe);
  if (!out) throw InputError("cannot write '" + path + "': " + std::strerror(errno));
  out.close();
  std::remove(probe.c_str());
}

void ensure_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw InputError("cannot create directory '" + dir +
                     "': " + (ec ? ec.message() : std::string("not a directory")));
  }
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

}  // namespace brdf::util
