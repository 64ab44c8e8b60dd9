// sketchbook.h — the paintings in the documents folder (~/PolyVox by default), as the desktop's
// Open and Save As dialogs list them: each <name>.pvox with its date and, when Save wrote one, its
// thumbnail <name>.png. The autosave's recovery files are not paintings and are not listed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pv::ui {

struct SketchbookEntry {
    std::string name;                 // the file's stem: what OpenFile and SaveAs take
    std::filesystem::path scene;      // <documents>/<name>.pvox
    std::filesystem::path thumbnail;  // <documents>/<name>.png, empty when there is none
    std::string modified;             // "2026-12-16 15:04" (local time)
    long long modified_order = 0;     // for sorting: newer is larger
};

// Newest first. A missing or unreadable folder is an empty sketchbook.
std::vector<SketchbookEntry> list_sketchbook(const std::filesystem::path& documents);

}  // namespace pv::ui
