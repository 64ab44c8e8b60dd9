#include "polyvox/ui/sketchbook.h"

#include <algorithm>
#include <chrono>
#include <ctime>

namespace pv::ui {

std::vector<SketchbookEntry> list_sketchbook(const std::filesystem::path& documents) {
    std::vector<SketchbookEntry> out;
    std::error_code ec;
    for (auto it = std::filesystem::directory_iterator(documents, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        const std::filesystem::path& p = it->path();
        if (p.extension() != ".pvox" || !it->is_regular_file(ec)) continue;
        const std::string stem = p.stem().string();
        if (stem == "recovery" || stem.rfind("recovery-", 0) == 0 || stem.empty() || stem.front() == '.')
            continue;
        SketchbookEntry e;
        e.name = stem;
        e.scene = p;
        std::filesystem::path thumb = p;
        thumb.replace_extension(".png");
        if (std::filesystem::is_regular_file(thumb, ec)) e.thumbnail = thumb;
        const auto written = std::filesystem::last_write_time(p, ec);
        if (!ec) {
            const auto sys = std::chrono::file_clock::to_sys(written);
            const std::time_t t = std::chrono::system_clock::to_time_t(
                std::chrono::time_point_cast<std::chrono::system_clock::duration>(sys));
            std::tm tm{};
            localtime_r(&t, &tm);
            char text[32];
            std::strftime(text, sizeof text, "%Y-%m-%d %H:%M", &tm);
            e.modified = text;
            e.modified_order = static_cast<long long>(t);
        }
        out.push_back(std::move(e));
    }
    std::sort(out.begin(), out.end(), [](const SketchbookEntry& a, const SketchbookEntry& b) {
        return a.modified_order != b.modified_order ? a.modified_order > b.modified_order : a.name < b.name;
    });
    return out;
}

}  // namespace pv::ui
