// WriteOutputFolder: lock, recover, plan; then nothing, a swap of folders by rename, or in place.
#include "cli/output_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <iterator>
#include <set>
#include <system_error>
#include <utility>

#include "cli/file_text.h"
#include "cli/output_fs.h"
#include "cli/output_lock.h"
#include "cli/output_recovery.h"

namespace kse {
namespace fs = std::filesystem;

namespace {

using output_fs::Exists;
using output_fs::IsRealDir;

/// OUT and the names kse uses beside it.
struct OutputPaths {
  fs::path out;
  fs::path tmp;   // the new folder, built beside OUT
  fs::path old;   // OUT between the two renames of the swap
  fs::path lock;  // the lock file
};

/// Resolves `dir` the way the kernel does (trailing slashes, `.`, `..`, linked parents), keeping its
/// last name unresolved so that OUT itself being a link is still seen (and refused). The temporary
/// folder must be a sibling of OUT, never inside it: `-o .` or `-o out/` name OUT by a path whose
/// lexical parent is OUT itself.
bool ResolveOutputPaths(const std::string& dir, OutputPaths* paths, std::string* error) {
  std::error_code ec;
  std::string text = dir;
  while (text.size() > 1 && text.back() == '/') text.pop_back();
  fs::path p = text.empty() ? fs::path() : fs::absolute(text, ec);
  if (p.empty() || ec) {
    *error = "'" + dir + "' is not a folder name";
    return false;
  }
  const std::string last = p.filename().string();
  p = last == "." || last == ".." ? fs::weakly_canonical(p, ec) : fs::weakly_canonical(p.parent_path(), ec) / last;
  if (ec || p.filename().empty() || p == p.root_path()) {
    *error = "cannot write the output into '" + dir + "'" + (ec ? ": " + ec.message() : "");
    return false;
  }
  paths->out = p;
  const std::string name = p.filename().string();
  // A shell in OUT (or in a folder of the user's in OUT) is moved along by a swap: while another
  // build runs, `.` or `..` may name that build's OUT.kse-old or OUT.kse-tmp, whose lock is not
  // OUT's. Building there would race that build's drain and strand the user's files beside OUT.
  for (const char* suffix : {".kse-tmp", ".kse-old"}) {
    if (EndsWith(name, suffix) && name.size() > std::string(suffix).size()) {
      *error = "'" + dir + "' is '" + p.string() + "', the temporary folder of a kse build of '" +
               name.substr(0, name.size() - std::string(suffix).size()) +
               "' (another build moved your working folder; cd into it again); nothing was written";
      return false;
    }
  }
  paths->tmp = p.parent_path() / (name + ".kse-tmp");
  paths->old = p.parent_path() / (name + ".kse-old");
  paths->lock = p.parent_path() / (name + ".kse-lock");
  return true;
}

/// True when `dir` is the root of a mount (a container volume): it cannot be renamed.
bool IsMountPoint(const fs::path& dir) {
  struct statx sx {};
  if (statx(AT_FDCWD, dir.c_str(), AT_SYMLINK_NOFOLLOW, STATX_BASIC_STATS, &sx) == 0 &&
      (sx.stx_attributes_mask & STATX_ATTR_MOUNT_ROOT) != 0) {
    return (sx.stx_attributes & STATX_ATTR_MOUNT_ROOT) != 0;
  }
  struct stat here {};
  struct stat up {};
  return lstat(dir.c_str(), &here) == 0 && stat(dir.parent_path().c_str(), &up) == 0 && here.st_dev != up.st_dev;
}

/// Why kse may not put `path` into `dir`, or "" when it may: every folder on the way must be a real
/// folder, and an entry at `path` itself must be one kse may replace or keep (`may_exist`: listed in
/// the manifest, or a user-owned file) or already hold exactly `text`. Links and files kse did not
/// write are never replaced, so they are never lost.
std::string Obstacle(const fs::path& dir, const std::string& path, const std::string& text, bool may_exist) {
  fs::path at = dir;
  const fs::path rel(path);
  for (auto it = rel.begin(); it != rel.end(); ++it) {
    at /= *it;
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(at, ec);
    if (!fs::exists(status)) return "";
    if (std::next(it) == rel.end()) break;
    if (!fs::is_directory(status)) {
      return "refusing to write '" + (dir / path).string() + "': '" + at.string() +
             "' is not a folder and kse did not make it (kse writes through no link and replaces no file of yours)";
    }
  }
  std::error_code ec;
  if (may_exist || (fs::is_regular_file(fs::symlink_status(at, ec)) && ReadFileBytes(at) == text)) return "";
  return "refusing to replace '" + at.string() + "': kse did not write it (it is not in " + kOutputManifest +
         "); move it away or delete it";
}

/// What a build changes, worked out before anything is touched.
struct Plan {
  bool existed = false;
  std::set<std::string> old_generated;        // OUT's manifest
  std::set<std::string> generated;            // this build's generated files
  std::map<std::string, std::string> writes;  // generated files that are new or changed
  std::map<std::string, std::string> creates; // user-owned files that are missing
  std::vector<std::string> unchanged;         // generated files whose bytes are the same
  std::vector<std::string> stale;             // generated before, not now, still there
  std::string manifest_text;
};

bool MakePlan(const OutputContext& out, const std::map<std::string, std::string>& extra, const fs::path& target,
              Plan* plan, WriteReport* report, std::string* error) {
  plan->existed = IsRealDir(target);
  if (plan->existed) plan->old_generated = ReadManifest(target);
  std::map<std::string, std::string> all(out.files().begin(), out.files().end());
  for (const auto& [path, text] : extra) all[path] = text;
  std::error_code ec;
  for (const auto& [path, text] : all) {
    if (!OutputContext::IsSafeRelativePath(path) || path == kOutputManifest) {
      *error = "refusing to write '" + path + "' outside the output folder";
      return false;
    }
    const bool user_owned = out.IsUserOwned(path);
    if (plan->existed) {
      *error = Obstacle(target, path, text, plan->old_generated.count(path) != 0 || user_owned);
      if (!error->empty()) return false;
    }
    const fs::path existing = target / path;
    if (user_owned) {
      if (plan->existed && Exists(existing)) {  // a file or a link of the user's: kept as it is
        if (ReadFileBytes(existing).find(kSkeletonMarker) != std::string::npos) report->skeletons.push_back(path);
        continue;
      }
      plan->creates[path] = text;
      report->created_user_files.push_back(path);
      if (text.find(kSkeletonMarker) != std::string::npos) report->skeletons.push_back(path);
      continue;
    }
    plan->generated.insert(path);
    plan->manifest_text += path + "\n";
    ++report->written;
    if (plan->old_generated.count(path) != 0 && fs::is_regular_file(fs::symlink_status(existing, ec)) &&
        ReadFileBytes(existing) == text) {
      plan->unchanged.push_back(path);
      ++report->unchanged;
    } else {
      plan->writes[path] = text;
    }
  }
  for (const std::string& path : plan->old_generated) {
    if (plan->generated.count(path) == 0 && fs::is_regular_file(fs::symlink_status(target / path, ec))) {
      plan->stale.push_back(path);
    }
  }
  return true;
}

/// Moves the entries of `from` that kse does not own into `to` (same relative paths), recursing
/// only into folders that hold generated paths.
bool KeepForeignEntries(const fs::path& from, const fs::path& to, const std::string& prefix,
                        const std::set<std::string>& ours, std::string* error) {
  std::vector<fs::path> entries;
  std::error_code ec;
  for (fs::directory_iterator it(from, ec), end; !ec && it != end; it.increment(ec)) entries.push_back(it->path());
  if (ec) {
    *error = "cannot read '" + from.string() + "': " + ec.message();
    return false;
  }
  for (const fs::path& entry : entries) {
    const std::string rel = prefix + entry.filename().string();
    if (IsOurs(rel, ours)) continue;  // a generated file: replaced, or dropped when stale
    const fs::path target = to / entry.filename();
    if (IsRealDir(entry) && (HoldsOurs(rel, ours) || IsRealDir(target))) {
      if (!output_fs::MakeDirs(target, ec) || !KeepForeignEntries(entry, target, rel + "/", ours, error)) {
        if (error->empty()) *error = "cannot create '" + target.string() + "'";
        return false;
      }
      continue;
    }
    // Nothing of this build is at `target` (user-owned files are created only where OUT has none);
    // should something be there, the entry stays in the old folder, whose drain keeps it.
    if (Exists(target)) continue;
    output_fs::Rename(entry, target, ec);
    if (ec) {
      *error = "cannot keep '" + entry.string() + "': " + ec.message();
      return false;
    }
  }
  return true;
}

/// Writes `files` below `root`, creating folders.
bool WriteFiles(const fs::path& root, const std::map<std::string, std::string>& files, std::string* error) {
  std::error_code ec;
  for (const auto& [path, text] : files) {
    if (!output_fs::MakeDirs((root / path).parent_path(), ec)) {
      *error = "cannot create '" + (root / path).parent_path().string() + "'";
      return false;
    }
    if (!output_fs::WriteFile(root / path, text, false, error)) return false;
  }
  return true;
}

/// The swap: OUT.kse-tmp gets the manifest first (so that a crash at any later step leaves a
/// folder whose own files are known), then the new files, then every entry of OUT kse did not
/// write; OUT -> OUT.kse-old, OUT.kse-tmp -> OUT; OUT.kse-old is drained. `cannot_rename` is set
/// when OUT itself cannot be renamed (a mount point: EBUSY, EXDEV), with OUT as it was.
bool Swap(const Plan& plan, const OutputPaths& paths, WriteReport* report, bool* cannot_rename, std::string* error) {
  std::error_code ec;
  // On failure the entries moved so far go back (the drain sorts them as a crash recovery would);
  // without an old OUT the new folder holds only files kse just wrote.
  auto undo = [&](const std::string& why) {
    *error = why;
    std::string ignored;
    std::error_code e;
    if (!plan.existed) {
      fs::remove_all(paths.tmp, e);
    } else if (IsRealDir(paths.tmp) && IsRealDir(paths.out)) {
      DrainLeftover(paths.tmp, paths.out, &report->notes, &ignored);
    }
    return false;
  };
  output_fs::Step();
  if (!fs::create_directory(paths.tmp, ec)) {
    *error = "cannot create '" + paths.tmp.string() + "'" + (ec ? ": " + ec.message() : "");
    return false;
  }
  if (!output_fs::WriteFile(paths.tmp / kOutputManifest, plan.manifest_text, false, error)) return undo(*error);
  if (!WriteFiles(paths.tmp, plan.writes, error) || !WriteFiles(paths.tmp, plan.creates, error)) return undo(*error);
  if (plan.existed) {
    std::set<std::string> ours = plan.old_generated;
    ours.insert(plan.generated.begin(), plan.generated.end());
    if (!KeepForeignEntries(paths.out, paths.tmp, "", ours, error)) return undo(*error);
    for (const std::string& path : plan.unchanged) {
      if (!output_fs::MakeDirs((paths.tmp / path).parent_path(), ec)) return undo("cannot create a folder in '" + paths.tmp.string() + "'");
      output_fs::Rename(paths.out / path, paths.tmp / path, ec);
      if (ec) return undo("cannot keep '" + (paths.out / path).string() + "': " + ec.message());
    }
    // The new folder takes OUT's mode: a `chmod 700 OUT` (or 775 for a group) outlives the swap.
    const fs::file_status out_status = fs::symlink_status(paths.out, ec);
    if (!ec) fs::permissions(paths.tmp, out_status.permissions(), ec);
    output_fs::Rename(paths.out, paths.old, ec);
    if (ec) {
      *cannot_rename = ec == std::errc::device_or_resource_busy || ec == std::errc::cross_device_link ||
                       ec == std::errc::permission_denied || ec == std::errc::operation_not_permitted;
      return undo("cannot replace '" + paths.out.string() + "': " + ec.message());
    }
  }
  output_fs::Rename(paths.tmp, paths.out, ec);
  if (ec) {
    std::error_code e;
    if (plan.existed) output_fs::Rename(paths.old, paths.out, e);
    return undo("cannot replace '" + paths.out.string() + "': " + ec.message());
  }
  report->swapped = true;
  if (plan.existed && !DrainLeftover(paths.old, paths.out, &report->notes, error)) {
    *error = "the new '" + paths.out.string() + "' is in place, but " + *error;
    return false;
  }
  return true;
}

/// Replaces `rel` in `dir` through `rel`.kse-new (written and synced first): a crash leaves the old
/// file or the new one, and a temporary the next build knows as its own.
bool ReplaceFile(const fs::path& dir, const std::string& rel, const std::string& text, bool no_replace,
                 std::string* error) {
  std::error_code ec;
  const fs::path path = dir / rel;
  const fs::path temp = dir / (rel + kOutputTempSuffix);
  if (!output_fs::MakeDirs(path.parent_path(), ec)) {
    *error = "cannot create '" + path.parent_path().string() + "'";
    return false;
  }
  if (!output_fs::WriteFile(temp, text, true, error)) return false;
  if (no_replace) {
    output_fs::RenameNoReplace(temp, path, ec);
    if (ec == std::errc::file_exists) {  // the user made it meanwhile: theirs wins
      output_fs::Remove(temp, ec);
      return true;
    }
  } else {
    output_fs::Rename(temp, path, ec);
  }
  if (ec) {
    *error = "cannot replace '" + path.string() + "': " + ec.message();
    return false;
  }
  return true;
}

std::string ManifestText(const std::set<std::string>& paths) {
  std::string text;
  for (const std::string& p : paths) text += p + "\n";
  return text;
}

/// In place, for an OUT that cannot be renamed: the manifest first lists old and new generated
/// files and the temporaries (so whatever a crash leaves is known as kse's; a listed temporary is
/// a stale generated file to the next build), then each file is replaced atomically,
/// stale generated files go, and the manifest is cut down to this build's. Nothing of the user's
/// is moved at all.
bool WriteInPlace(const Plan& plan, const OutputPaths& paths, WriteReport* report, std::string* error) {
  std::error_code ec;
  if (!output_fs::MakeDirs(paths.out, ec)) {
    *error = "cannot create '" + paths.out.string() + "'";
    return false;
  }
  // The temporaries this build writes through: one an interrupted in-place build left is listed
  // in the manifest (below, before it is written) and goes; any other file of that name is
  // somebody's, and is neither truncated nor renamed over a generated file.
  std::set<std::string> temps;
  for (const auto& [path, text] : plan.writes) temps.insert(path + kOutputTempSuffix);
  for (const auto& [path, text] : plan.creates) temps.insert(path + kOutputTempSuffix);
  for (const std::string& temp : temps) {
    if (!Exists(paths.out / temp)) continue;
    if (plan.old_generated.count(temp) == 0 || !fs::is_regular_file(fs::symlink_status(paths.out / temp, ec))) {
      *error = "refusing to replace '" + (paths.out / temp).string() + "': kse did not write it (it writes '" +
               temp.substr(0, temp.size() - std::string(kOutputTempSuffix).size()) +
               "' through that name); move it away or delete it";
      return false;
    }
    output_fs::Remove(paths.out / temp, ec);
  }
  const fs::path manifest_temp = paths.out / (std::string(kOutputManifest) + kOutputTempSuffix);
  if (fs::is_regular_file(fs::symlink_status(manifest_temp, ec))) output_fs::Remove(manifest_temp, ec);
  std::set<std::string> both = plan.old_generated;
  both.insert(plan.generated.begin(), plan.generated.end());
  both.insert(temps.begin(), temps.end());
  const std::string current = ReadFileBytes(paths.out / kOutputManifest);
  if (ManifestText(both) != current && !ReplaceFile(paths.out, kOutputManifest, ManifestText(both), false, error)) {
    return false;
  }
  for (const auto& [path, text] : plan.writes) {
    if (!ReplaceFile(paths.out, path, text, false, error)) return false;
  }
  for (const auto& [path, text] : plan.creates) {
    if (!ReplaceFile(paths.out, path, text, true, error)) return false;
  }
  for (const std::string& path : plan.stale) {
    output_fs::Remove(paths.out / path, ec);
    if (ec) {
      *error = "cannot remove the stale '" + (paths.out / path).string() + "': " + ec.message();
      return false;
    }
  }
  if (plan.manifest_text != ManifestText(both) && !ReplaceFile(paths.out, kOutputManifest, plan.manifest_text, false, error)) {
    return false;
  }
  report->in_place = true;
  return true;
}

}  // namespace

bool WriteOutputFolder(const OutputContext& out, const std::string& dir, const std::map<std::string, std::string>& extra,
                       WriteReport* report, std::string* error, const WriteOptions& options) {
  OutputPaths paths;
  if (!ResolveOutputPaths(dir, &paths, error)) return false;
  auto not_a_folder = [&] {
    std::error_code ec;
    const fs::file_status s = fs::symlink_status(paths.out, ec);
    return fs::exists(s) && !fs::is_directory(s);
  };
  if (not_a_folder()) {
    *error = "'" + dir + "' exists and is not a folder";
    return false;
  }
  std::error_code ec;
  if (!output_fs::MakeDirs(paths.out.parent_path(), ec)) {
    *error = "cannot create '" + paths.out.parent_path().string() + "'";
    return false;
  }

  // The lock lives beside OUT; where OUT's parent cannot be written (a volume mounted at /out),
  // inside OUT, and then OUT can only be written in place.
  OutputLock lock;
  bool lock_inside = false;
  if (access(paths.out.parent_path().c_str(), W_OK) != 0 && IsRealDir(paths.out)) {
    lock_inside = true;
    paths.lock = paths.out / ".kse-lock";
  }
  const std::function<void()> on_wait = [&] {
    if (options.on_wait) options.on_wait(paths.lock.string());
  };
  if (!lock.Acquire(paths.lock, options.lock_timeout, on_wait, error)) return false;

  if (!RecoverInterruptedBuild(paths.out, paths.tmp, paths.old, &report->notes, error)) return false;
  if (not_a_folder()) {
    *error = "'" + dir + "' exists and is not a folder";
    return false;
  }
  Plan plan;
  if (!MakePlan(out, extra, paths.out, &plan, report, error)) return false;
  const bool nothing_changed = plan.existed && plan.writes.empty() && plan.creates.empty() && plan.stale.empty() &&
                               ReadFileBytes(paths.out / kOutputManifest) == plan.manifest_text;
  if (nothing_changed) return true;  // no swap: a shell sitting in OUT stays in a live folder

  // A swap replaces OUT itself: a shell sitting in OUT (`-o .`; kse's working folder is the
  // shell's) would be left in a deleted folder, and a mount point cannot be renamed at all.
  std::error_code cwd_ec;
  const bool in_cwd = plan.existed && fs::equivalent(fs::current_path(cwd_ec), paths.out, cwd_ec);
  if (!options.in_place && !lock_inside && !in_cwd && !(plan.existed && IsMountPoint(paths.out))) {
    bool cannot_rename = false;
    if (Swap(plan, paths, report, &cannot_rename, error)) return true;
    if (!cannot_rename) return false;
  }
  error->clear();
  return WriteInPlace(plan, paths, report, error);
}

}  // namespace kse
