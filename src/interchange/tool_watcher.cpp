#include "polyvox/interchange/tool_watcher.h"

#include "polyvox/core/data_root.h"

namespace pv::interchange {

ToolWatcher::ToolWatcher() : seen_(scan()) {}

std::map<std::string, ToolWatcher::Seen> ToolWatcher::scan() const {
    std::map<std::string, Seen> out;
    std::error_code ec;
    std::filesystem::path folder;
    try {
        folder = std::filesystem::path(data_root()) / "kernels" / "tools";
    } catch (const std::exception&) {
        return out;
    }
    for (auto it = std::filesystem::directory_iterator(folder, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        if (it->path().extension() != ".cl" || !it->is_regular_file(ec)) continue;
        Seen s;
        s.time = it->last_write_time(ec);
        s.size = it->file_size(ec);
        if (!ec) out.emplace(it->path().stem().string(), s);
    }
    return out;
}

ToolFolderChanges ToolWatcher::poll() {
    std::map<std::string, Seen> now = scan();
    ToolFolderChanges c;
    for (const auto& [name, s] : now) {
        const auto before = seen_.find(name);
        if (before == seen_.end())
            c.added.push_back(name);
        else if (before->second.time != s.time || before->second.size != s.size)
            c.changed.push_back(name);
    }
    for (const auto& [name, s] : seen_)
        if (!now.count(name)) c.removed.push_back(name);
    seen_ = std::move(now);
    return c;
}

}  // namespace pv::interchange
