#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "dynamics_node/core/contact/ContactTableSource.hpp"

namespace railcosim::dynamics::io {

/// The start-up cache of wheel–rail contact tables (docs/contact.md §3): a table is built once
/// per input set (ContactTableKey), stored in `folder` as contact-table-vN-KEY.bin (N:
/// kFormatVersion) and read back by later runs, bit for bit. Reading checks the whole file (magic,
/// format version, sizes, checksum, key, grid and material) before it is used; a file that does not
/// verify is ignored with a warning and the table rebuilt. Writing is atomic (a temporary file in
/// the same folder, renamed), so parallel runs never see half a file; a folder that cannot be
/// written is a warning, never a failure of the run. Messages go to the `log` callback (the node's
/// logger).
class ContactTableCache final : public contact::ContactTableSource {
 public:
  static constexpr std::uint32_t kFormatVersion = 1;  ///< of the file layout, bump on change
  static constexpr const char* kEnvironmentVariable = "RAILCOSIM_CACHE_DIR";

  enum class Level { Info, Warning };
  using Log = std::function<void(Level, const std::string&)>;

  /// folder empty: no cache, every table is built.
  ContactTableCache(std::filesystem::path folder, Log log);

  /// RAILCOSIM_CACHE_DIR if set (empty: no cache), else $XDG_CACHE_HOME/railcosim, else
  /// $HOME/.cache/railcosim, else none.
  static std::filesystem::path folderFromEnvironment();

  /// The stored table of these inputs, or a newly built one (then stored).
  std::unique_ptr<contact::ContactTable> table(
      const contact::ContactGeometry& geometry, const contact::ElasticMaterial& material,
      const contact::ContactTableGrid& grid) const override;

  /// The table stored under key if its file verifies against key, grid and material; null if
  /// there is none (silently) or it does not verify (a warning). Never throws for a bad file.
  std::unique_ptr<contact::ContactTable> read(const std::string& key,
                                              const contact::ElasticMaterial& material,
                                              const contact::ContactTableGrid& grid) const;
  /// Stores the table under key atomically; false (and a warning) if it cannot.
  bool write(const std::string& key, const contact::ContactTable& table) const;

  std::filesystem::path fileFor(const std::string& key) const;
  const std::filesystem::path& folder() const { return folder_; }

 private:
  void say(Level level, const std::string& text) const;

  std::filesystem::path folder_;
  Log log_;
};

}  // namespace railcosim::dynamics::io
