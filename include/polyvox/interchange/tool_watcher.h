// tool_watcher.h — hot reload's eyes: the tool folder (kernels/tools under data_root()) as it was
// at the last look, so the session can rebuild a tool whose file changed while PolyVox runs and
// list one that was added or removed. Writing a new brush is: save a file, paint.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace pv::interchange {

struct ToolFolderChanges {
    std::vector<std::string> added, changed, removed;  // tool names, sorted
    bool any() const { return !added.empty() || !changed.empty() || !removed.empty(); }
};

class ToolWatcher {
public:
    ToolWatcher();  // remembers the folder as it is now
    // What changed since the last look (a file's time or size). A folder that cannot be read
    // looks empty: every tool "removed" until it can be read again.
    ToolFolderChanges poll();

private:
    struct Seen {
        std::filesystem::file_time_type time;
        std::uintmax_t size = 0;
    };
    std::map<std::string, Seen> scan() const;
    std::map<std::string, Seen> seen_;
};

}  // namespace pv::interchange
