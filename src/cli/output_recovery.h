// Recovering OUT.kse-tmp and OUT.kse-old from an interrupted `kse build`: nothing of the user's is deleted.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace kse {

/// The file that lists the generated files of an output folder, one relative path a line.
inline constexpr const char kOutputManifest[] = ".kse-manifest";

/// What an in-place write of NAME goes to first (renamed over NAME once it is whole).
inline constexpr const char kOutputTempSuffix[] = ".kse-new";

/// The safe relative paths `dir`/.kse-manifest lists (none when it is missing).
std::set<std::string> ReadManifest(const std::filesystem::path& dir);

/// True when kse wrote the entry at `rel` of a folder whose manifest is `manifest`: a listed file
/// (an in-place build lists its temporaries `NAME.kse-new` too), the manifest or its temporary.
bool IsOurs(const std::string& rel, const std::set<std::string>& manifest);

/// True when some path of `manifest` lies below the folder `rel`.
bool HoldsOurs(const std::string& rel, const std::set<std::string>& manifest);

/// Empties `leftover` (a temporary or old folder of an interrupted build) into `out` and removes
/// it. Files kse wrote there (the leftover's manifest) are deleted, or moved back when `out` lists
/// them and lacks them (an unchanged generated file on its way); every other entry is moved to the
/// same path in `out`, or, when `out` already has a different entry there, to PATH.kse-recovered
/// (noted in `notes`). Only a byte-identical copy of a file `out` has is deleted. The manifest goes
/// last, so a crash in the middle leaves a leftover that a next call still sorts the same way.
bool DrainLeftover(const std::filesystem::path& leftover, const std::filesystem::path& out,
                   std::vector<std::string>* notes, std::string* error);

/// Puts back what an interrupted build left beside `out`: with `out` missing and `old` present the
/// swap stopped between its two renames, so `old` becomes `out` again; then `tmp` and `old` are
/// drained into `out`. Call it holding the output lock.
bool RecoverInterruptedBuild(const std::filesystem::path& out, const std::filesystem::path& tmp,
                             const std::filesystem::path& old, std::vector<std::string>* notes,
                             std::string* error);

}  // namespace kse
