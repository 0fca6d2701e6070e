#pragma once

#include <filesystem>
#include <string_view>

namespace railcosim::coupler::core {

/// Replaces `target` with `text` so that a reader sees the old or the new content, never a
/// mix or a truncated file: writes a hidden temporary file in the same folder, fsyncs it,
/// renames it over `target` and fsyncs the folder. Every step is checked; on failure the
/// temporary file is removed, `target` keeps its old content and ResultsWriteError names it.
void writeAtomically(const std::filesystem::path& target, std::string_view text);

}  // namespace railcosim::coupler::core
