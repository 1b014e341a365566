// DrainLeftover / RecoverInterruptedBuild: move back what is not kse's, delete only what kse wrote.
#include "cli/output_recovery.h"

#include <sstream>
#include <system_error>

#include "cli/file_text.h"
#include "cli/output_fs.h"
#include "emit/output_context.h"

namespace kse {
namespace fs = std::filesystem;

namespace {

using output_fs::Exists;
using output_fs::IsRealDir;

/// Moves `from` to `to`; when something else is at `to`, to the first free `to`.kse-recovered[-N].
bool MoveBack(const fs::path& from, const fs::path& to, std::vector<std::string>* notes, std::string* error) {
  std::error_code ec;
  if (!output_fs::MakeDirs(to.parent_path(), ec)) {
    *error = "cannot recover '" + from.string() + "': cannot create '" + to.parent_path().string() + "'";
    return false;
  }
  if (!Exists(to)) {
    output_fs::RenameNoReplace(from, to, ec);
    if (!ec) return true;
    if (ec != std::errc::file_exists) {
      *error = "cannot recover '" + from.string() + "' into '" + to.string() + "': " + ec.message();
      return false;
    }
  }
  std::error_code e1;
  std::error_code e2;
  if (fs::is_regular_file(fs::symlink_status(from, e1)) && fs::is_regular_file(fs::symlink_status(to, e2))) {
    bool read_from = false;
    bool read_to = false;
    if (ReadFileBytes(from, &read_from) == ReadFileBytes(to, &read_to) && read_from && read_to) {
      output_fs::Remove(from, ec);  // the same bytes are in `out` already
      if (!ec) return true;
    }
  }
  for (int n = 1;; ++n) {
    fs::path spare = to;
    spare += n == 1 ? std::string(".kse-recovered") : ".kse-recovered-" + std::to_string(n);
    if (Exists(spare)) continue;
    output_fs::RenameNoReplace(from, spare, ec);
    if (ec == std::errc::file_exists) continue;
    if (ec) {
      *error = "cannot recover '" + from.string() + "' into '" + spare.string() + "': " + ec.message();
      return false;
    }
    notes->push_back("kept '" + from.string() + "' from an interrupted build as '" + spare.string() + "' ('" +
                     to.string() + "' differs)");
    return true;
  }
}

bool Drain(const fs::path& from, const fs::path& to, const std::string& prefix, const std::set<std::string>& from_ours,
           const std::set<std::string>& to_ours, std::vector<std::string>* notes, std::string* error) {
  std::vector<fs::path> entries;  // read first: the loop changes the folder
  std::error_code ec;
  for (fs::directory_iterator it(from, ec), end; !ec && it != end; it.increment(ec)) entries.push_back(it->path());
  if (ec) {
    *error = "cannot read '" + from.string() + "': " + ec.message();
    return false;
  }
  for (const fs::path& entry : entries) {
    const std::string name = entry.filename().string();
    const std::string rel = prefix + name;
    if (rel == kOutputManifest) continue;  // removed last, by DrainLeftover
    const fs::path dest = to / name;
    // A folder is sorted entry by entry when it holds files of ours or `out` has it too; else it
    // moves whole.
    if (IsRealDir(entry) && (IsRealDir(dest) || (!Exists(dest) && HoldsOurs(rel, from_ours)))) {
      if (!Drain(entry, dest, rel + "/", from_ours, to_ours, notes, error)) return false;
      output_fs::Remove(entry, ec);
      if (ec) {
        *error = "cannot remove '" + entry.string() + "': " + ec.message();
        return false;
      }
      continue;
    }
    if (!IsRealDir(entry) && IsOurs(rel, from_ours) && !(to_ours.count(rel) != 0 && !Exists(dest))) {
      output_fs::Remove(entry, ec);
      if (ec) {
        *error = "cannot remove '" + entry.string() + "': " + ec.message();
        return false;
      }
      continue;
    }
    if (!MoveBack(entry, dest, notes, error)) return false;
  }
  return true;
}

}  // namespace

bool HoldsOurs(const std::string& rel, const std::set<std::string>& manifest) {
  const std::string prefix = rel + "/";
  auto it = manifest.lower_bound(prefix);
  return it != manifest.end() && it->compare(0, prefix.size(), prefix) == 0;
}

std::set<std::string> ReadManifest(const fs::path& dir) {
  std::set<std::string> paths;
  std::istringstream manifest(ReadFileBytes(dir / kOutputManifest));
  for (std::string line; std::getline(manifest, line);) {
    if (OutputContext::IsSafeRelativePath(line)) paths.insert(line);
  }
  return paths;
}

bool IsOurs(const std::string& rel, const std::set<std::string>& manifest) {
  // The in-place temporaries of generated files are listed in the manifest before they are
  // written: a NAME.kse-new it does not list is somebody's file, whatever its name. So is a
  // .kse-lock found in a folder that is swapped: kse locks inside OUT only when it writes in place.
  return rel == kOutputManifest || manifest.count(rel) != 0 ||
         rel == std::string(kOutputManifest) + kOutputTempSuffix;
}

bool DrainLeftover(const fs::path& leftover, const fs::path& out, std::vector<std::string>* notes,
                   std::string* error) {
  if (!Drain(leftover, out, "", ReadManifest(leftover), ReadManifest(out), notes, error)) return false;
  std::error_code ec;
  if (Exists(leftover / kOutputManifest)) output_fs::Remove(leftover / kOutputManifest, ec);
  if (!ec) output_fs::Remove(leftover, ec);
  if (ec) {
    *error = "cannot remove '" + leftover.string() + "': " + ec.message();
    return false;
  }
  return true;
}

bool RecoverInterruptedBuild(const fs::path& out, const fs::path& tmp, const fs::path& old,
                             std::vector<std::string>* notes, std::string* error) {
  for (const fs::path& p : {tmp, old}) {
    if (Exists(p) && !IsRealDir(p)) {
      *error = "'" + p.string() + "' is in the way: kse keeps its temporary folders under that name; move it away";
      return false;
    }
  }
  std::error_code ec;
  if (!Exists(out) && IsRealDir(old)) {
    output_fs::Rename(old, out, ec);  // the swap stopped between its two renames: undo the first
    if (ec) {
      *error = "cannot move '" + old.string() + "' back to '" + out.string() + "': " + ec.message();
      return false;
    }
    notes->push_back("restored '" + out.string() + "' from '" + old.string() + "' (an interrupted build)");
  }
  for (const fs::path& leftover : {tmp, old}) {
    if (!IsRealDir(leftover)) continue;
    if (!output_fs::MakeDirs(out, ec)) {
      *error = "cannot create '" + out.string() + "'";
      return false;
    }
    if (!DrainLeftover(leftover, out, notes, error)) return false;
    notes->push_back("recovered '" + leftover.string() + "' (an interrupted build): every file kse did not write is back in '" +
                     out.string() + "'");
  }
  return true;
}

}  // namespace kse
