// vox_palette.cpp — exact palettes and median cut (vox_palette.h).
#include "vox_palette.h"

#include <algorithm>
#include <cstdlib>

namespace pv::interchange {
namespace {

constexpr size_t kEntries = 255;

struct ColourCount {
    uint32_t rgb;
    uint64_t count;
};

int channel(uint32_t rgb, int c) { return int((rgb >> (8 * c)) & 0xFFu); }

// A box of colours: entries [begin, end) of the list, and its widest channel.
struct Box {
    size_t begin, end;
    int widest = 0;  // the channel of the largest range
    int range = 0;   // max - min along it
};

Box measured(const std::vector<ColourCount>& list, size_t begin, size_t end) {
    Box box{begin, end};
    for (int c = 0; c < 3; ++c) {
        int lo = 255, hi = 0;
        for (size_t e = begin; e < end; ++e) {
            lo = std::min(lo, channel(list[e].rgb, c));
            hi = std::max(hi, channel(list[e].rgb, c));
        }
        if (hi - lo > box.range) box.range = hi - lo, box.widest = c;
    }
    return box;
}

uint32_t mean_colour(const std::vector<ColourCount>& list, const Box& box) {
    uint64_t weight = 0, sum[3] = {0, 0, 0};
    for (size_t e = box.begin; e < box.end; ++e) {
        weight += list[e].count;
        for (int c = 0; c < 3; ++c) sum[c] += list[e].count * uint64_t(channel(list[e].rgb, c));
    }
    uint32_t rgb = 0;
    for (int c = 0; c < 3; ++c) rgb |= uint32_t((sum[c] + weight / 2) / weight) << (8 * c);
    return rgb;
}

}  // namespace

VoxPalette build_vox_palette(const std::unordered_map<uint32_t, uint64_t>& voxels_of_colour) {
    // Most used first, then by value: the same voxels always give the same file.
    std::vector<ColourCount> list;
    list.reserve(voxels_of_colour.size());
    for (const auto& [rgb, count] : voxels_of_colour)
        list.push_back({rgb & 0xFFFFFFu, std::max<uint64_t>(count, 1)});
    std::sort(list.begin(), list.end(), [](const ColourCount& a, const ColourCount& b) {
        return a.count != b.count ? a.count > b.count : a.rgb < b.rgb;
    });

    VoxPalette palette;
    if (list.size() <= kEntries) {
        for (const ColourCount& c : list) {
            palette.index[c.rgb] = uint8_t(palette.colours.size() + 1);
            palette.colours.push_back(c.rgb);
        }
        return palette;
    }

    std::vector<Box> boxes{measured(list, 0, list.size())};
    while (boxes.size() < kEntries) {
        // The widest box is cut: that is the one whose colours are furthest from one entry.
        auto widest = std::max_element(boxes.begin(), boxes.end(),
                                       [](const Box& a, const Box& b) { return a.range < b.range; });
        if (widest->range == 0) break;  // every box holds one colour
        const Box box = *widest;
        const int c = box.widest;
        std::sort(list.begin() + long(box.begin), list.begin() + long(box.end),
                  [c](const ColourCount& a, const ColourCount& b) {
                      return channel(a.rgb, c) != channel(b.rgb, c) ? channel(a.rgb, c) < channel(b.rgb, c)
                                                                    : a.rgb < b.rgb;
                  });
        uint64_t total = 0;
        for (size_t e = box.begin; e < box.end; ++e) total += list[e].count;
        uint64_t below = 0;
        size_t cut = box.begin;
        while (cut < box.end - 1 && 2 * (below + list[cut].count) <= total) below += list[cut++].count;
        cut = std::clamp(cut, box.begin + 1, box.end - 1);
        *widest = measured(list, box.begin, cut);
        boxes.push_back(measured(list, cut, box.end));
    }

    for (const Box& box : boxes) {
        const uint32_t entry = mean_colour(list, box);
        const auto index = uint8_t(palette.colours.size() + 1);
        palette.colours.push_back(entry);
        for (size_t e = box.begin; e < box.end; ++e) {
            palette.index[list[e].rgb] = index;
            for (int c = 0; c < 3; ++c)
                palette.largest_error = std::max(
                    palette.largest_error, uint32_t(std::abs(channel(list[e].rgb, c) - channel(entry, c))));
        }
    }
    return palette;
}

}  // namespace pv::interchange
