// p2p_patches: lists, shows, removes, exports and imports the entries of a library of
// verified patches (docs/patch_library.md).
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "prompts_to_pavement/library/patch_library.hpp"

namespace {

constexpr int kDone = 0;
constexpr int kFailed = 1;
constexpr int kUsage = 2;

int usage() {
  std::cerr << "usage: p2p_patches LIBRARY list\n"
               "       p2p_patches LIBRARY show ID\n"
               "       p2p_patches LIBRARY rm ID\n"
               "       p2p_patches LIBRARY export FILE   every entry, one JSON object a line\n"
               "       p2p_patches LIBRARY import FILE   adds the entries of an export\n"
               "  LIBRARY is the SQLite file of --patch-library (created when missing).\n"
               "  Exit code: 0 done, 1 the library or the file could not be used, 2 bad "
               "arguments.\n";
  return kUsage;
}

bool parseId(const std::string& text, std::int64_t& id) {
  try {
    std::size_t used = 0;
    id = std::stoll(text, &used);
    return used == text.size() && id > 0;
  } catch (const std::exception&) {
    return false;
  }
}

int fail(const std::string& message) {
  std::cerr << "p2p_patches: " << message << '\n';
  return kFailed;
}

int list(p2p::library::PatchLibrary& library) {
  const auto entries = library.list();
  if (!entries) return fail(entries.error());
  std::cout << std::left << std::setw(6) << "id" << std::setw(9) << "state" << std::setw(8)
            << "reuses" << std::setw(6) << "good" << std::setw(5) << "bad" << std::setw(10)
            << "verified"
            << "failure and scene\n";
  for (const p2p::library::Entry& entry : entries.value()) {
    const auto& signature = entry.signature;
    std::string blockers;
    for (const auto& blocker : signature.blockers) {
      if (!blockers.empty()) blockers += ", ";
      std::ostringstream one;
      one << std::fixed << std::setprecision(0) << blocker.kind << ' ' << blocker.length_m
          << " m at " << blocker.ahead_m << " m";
      blockers += one.str();
    }
    std::cout << std::setw(6) << entry.id << std::setw(9)
              << (entry.retired        ? "retired"
                  : entry.bad_ends > 0 ? "demoted"
                                       : "live")
              << std::setw(8) << entry.reuses << std::setw(6) << entry.good_ends << std::setw(5)
              << entry.bad_ends << std::setw(10)
              << entry.verification.value("decision", std::string("?"))
              << signature.failed_node_path << " (" << signature.reason_kind << "); "
              << signature.lanes.size() << " lanes; "
              << (blockers.empty() ? "no blocker" : blockers) << "; " << signature.oncoming
              << " oncoming\n";
  }
  return kDone;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() < 2) return usage();
  const std::string& command = args[1];
  const bool takes_argument =
      command == "show" || command == "rm" || command == "export" || command == "import";
  if ((command == "list" && args.size() != 2) || (takes_argument && args.size() != 3) ||
      (!takes_argument && command != "list")) {
    return usage();
  }
  // Before the library is opened: bad arguments create no file.
  std::int64_t id = 0;
  if ((command == "show" || command == "rm") && !parseId(args[2], id)) return usage();
  p2p::library::PatchLibrary::Opened opened = p2p::library::PatchLibrary::open(args[0]);
  if (!opened.library) return fail(opened.warning);
  if (!opened.notice.empty()) std::cerr << "p2p_patches: " << opened.notice << '\n';
  p2p::library::PatchLibrary& library = *opened.library;

  if (command == "list") return list(library);
  if (command == "show" || command == "rm") {
    if (command == "show") {
      const auto entry = library.get(id);
      if (!entry) return fail(entry.error());
      std::cout << toJson(entry.value()).dump(2) << '\n';
      return kDone;
    }
    const auto removed = library.remove(id);
    if (!removed) return fail(removed.error());
    if (!removed.value()) return fail("no entry " + args[2] + " in " + library.path());
    std::cout << "removed entry " << id << '\n';
    return kDone;
  }
  if (command == "export") {
    const auto lines = library.exportJsonLines();
    if (!lines) return fail(lines.error());
    std::ofstream out(args[2]);
    out << lines.value();
    if (!out) return fail("cannot write " + args[2]);
    return kDone;
  }
  std::ifstream in(args[2]);
  if (!in) return fail("cannot read " + args[2]);
  const auto imported = library.importJsonLines(in);
  if (!imported) return fail(args[2] + ": " + imported.error());
  std::cout << "imported " << imported.value() << " entries into " << library.path() << '\n';
  return kDone;
}
