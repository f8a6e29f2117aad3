// Save and load the whole knowledge base, so a restarted daemon resumes its knowledge.
// File layout (docs/KB.md): "FLKBSNP1", u32 format version, u32 record count, records (kb/codec.h, local
// keys included), then a 32-byte BLAKE2b digest of everything before it.
#pragma once

#include <string>

#include "kb/knowledge_base.h"
#include "kb/status.h"

namespace flotilla::kb {

/// Writes every set record of `kb`, tombstones included, to `path` atomically: a temporary file in the same
/// folder is written, fsynced and renamed over `path`, then the folder is fsynced. On failure `path` is
/// untouched.
Status save_snapshot(const KnowledgeBase& kb, const std::string& path);

/// Reads `path` and restores its records into `kb` (each merged by version, so newer knowledge is kept).
/// A missing, truncated or corrupted file is rejected with a reason and `kb` is not changed.
/// @param records_loaded set to the number of records in the file on success (may be null).
Status load_snapshot(const std::string& path, KnowledgeBase& kb, size_t* records_loaded = nullptr);

/// Moves a snapshot that failed to load out of the way, to "PATH.corrupt-<unix seconds>" (or that name with
/// "-N" if taken), so the next save does not overwrite the records it may still hold, nor the evidence.
/// `moved_to` is set to the new name on success; on failure nothing moved and the message says why.
Status quarantine_snapshot(const std::string& path, std::string& moved_to);

}  // namespace flotilla::kb
