#pragma once
// The checkpoint file (spec/checkpoint.md CKPT-1, CKPT-2): "OMNICKPT", the format version (u32), the payload's length
// (u64), the payload (the run's state, app/explore/simulation.h), and the CRC-32 of everything before it (u32);
// little-endian. Written to a temporary file in the same folder, flushed to disk and renamed over the old one, so
// that a crash mid-write leaves the last good checkpoint.

#include <cstdint>
#include <string>
#include <vector>

#include "omnitopo/core/result.h"

namespace omnitopo::explore {

/// The format version this build writes and reads.
inline constexpr std::uint32_t kCheckpointVersion = 2;
/// Bytes before the payload: magic, version, length.
inline constexpr std::size_t kCheckpointHeaderBytes = 20;

/// The whole file's bytes for a payload.
std::vector<std::uint8_t> encodeCheckpoint(const std::vector<std::uint8_t>& payload);

/// The payload of a checkpoint file's bytes. Error naming what is wrong (CKPT-1): too short for its header or its
/// length ("truncated at byte N"), not a checkpoint (magic), another format version ("version V, this build reads
/// W"), bytes after the checksum, or a checksum mismatch (both values).
Result<std::vector<std::uint8_t>> decodeCheckpoint(const std::vector<std::uint8_t>& file);

/// Writes encodeCheckpoint(payload) to path atomically (CKPT-2): path + ".tmp", fsync, rename, fsync of the folder.
/// Error (path named, the old file untouched) when any step fails.
Status writeCheckpointFile(const std::string& path, const std::vector<std::uint8_t>& payload);

/// The payload of the checkpoint at path; Error naming the file and what is wrong (unreadable, or decodeCheckpoint's).
Result<std::vector<std::uint8_t>> readCheckpointFile(const std::string& path);

}  // namespace omnitopo::explore
