#include "omnitopo/app/explore/checkpoint_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "omnitopo/core/state_bytes.h"

namespace omnitopo::explore {

namespace {
constexpr char kMagic[8] = {'O', 'M', 'N', 'I', 'C', 'K', 'P', 'T'};

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

Status systemError(const std::string& what, const std::string& path) {
  return Error{what + ": " + std::strerror(errno), path};
}

// write(2) until every byte is out (it may write fewer than asked).
bool writeAll(int fd, const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}
}  // namespace

std::vector<std::uint8_t> encodeCheckpoint(const std::vector<std::uint8_t>& payload) {
  StateWriter out;
  for (char c : kMagic) out.u8(static_cast<std::uint8_t>(c));
  out.u32(kCheckpointVersion);
  out.u64(payload.size());
  std::vector<std::uint8_t> file = out.bytes();
  file.insert(file.end(), payload.begin(), payload.end());
  const std::uint32_t crc = crc32(file.data(), file.size());
  StateWriter tail;
  tail.u32(crc);
  file.insert(file.end(), tail.bytes().begin(), tail.bytes().end());
  OMNITOPO_ENSURES("CKPT-1", file.size() == kCheckpointHeaderBytes + payload.size() + 4);
  return file;
}

Result<std::vector<std::uint8_t>> decodeCheckpoint(const std::vector<std::uint8_t>& file) {
  if (file.size() < kCheckpointHeaderBytes)
    return Error{"truncated at byte " + std::to_string(file.size()) + ": the header needs " +
                     std::to_string(kCheckpointHeaderBytes) + " bytes",
                 "checkpoint header"};
  if (std::memcmp(file.data(), kMagic, sizeof kMagic) != 0)
    return Error{"not an omnitopo checkpoint (its first 8 bytes are not \"OMNICKPT\")", "checkpoint header"};
  StateReader head(file.data() + 8, 12, 8);
  const std::uint32_t version = head.u32("version");
  const std::uint64_t length = head.u64("length");
  if (version != kCheckpointVersion)
    return Error{"format version " + std::to_string(version) + ", this build reads version " +
                     std::to_string(kCheckpointVersion),
                 "checkpoint header"};
  const std::size_t body = file.size() - kCheckpointHeaderBytes;
  if (body < 4 || length > body - 4)
    return Error{"truncated at byte " + std::to_string(file.size()) + ": the header announces " +
                     std::to_string(length) + " bytes of state and a 4-byte checksum",
                 "checkpoint"};
  if (length < body - 4) return Error{std::to_string(body - 4 - length) + " bytes follow the checksum", "checkpoint"};
  const std::size_t crc_at = kCheckpointHeaderBytes + static_cast<std::size_t>(length);
  StateReader tail(file.data() + crc_at, 4, crc_at);
  const std::uint32_t stored = tail.u32("checksum");
  const std::uint32_t computed = crc32(file.data(), crc_at);
  if (stored != computed)
    return Error{"checksum mismatch: the file says " + hex32(stored) + ", its bytes give " + hex32(computed) +
                     " (the file is corrupt)",
                 "checkpoint"};
  return std::vector<std::uint8_t>(file.begin() + kCheckpointHeaderBytes, file.begin() + static_cast<long>(crc_at));
}

Status writeCheckpointFile(const std::string& path, const std::vector<std::uint8_t>& payload) {
  const std::vector<std::uint8_t> bytes = encodeCheckpoint(payload);
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return systemError("cannot create", tmp);
  const bool written = writeAll(fd, bytes) && ::fsync(fd) == 0;
  const int saved = errno;
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) {
    errno = written ? errno : saved;
    Status s = systemError("cannot write", tmp);
    ::unlink(tmp.c_str());
    return s;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    Status s = systemError("cannot rename " + tmp + " over it", path);
    ::unlink(tmp.c_str());
    return s;
  }
  OMNITOPO_ENSURES("CKPT-2", !std::filesystem::exists(tmp));
  // The rename itself is durable only once the folder's entry is on disk.
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return Ok{};
}

Result<std::vector<std::uint8_t>> readCheckpointFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open the checkpoint", path};
  std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Error{"cannot read the checkpoint", path};
  auto payload = decodeCheckpoint(file);
  if (!payload.ok()) return Error{payload.error().message, path + ": " + payload.error().where};
  return payload;
}

}  // namespace omnitopo::explore
