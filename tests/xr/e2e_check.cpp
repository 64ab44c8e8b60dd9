// polyvox_xr_e2e_check — judges one end-to-end run against a real runtime (tests/xr/runtime_e2e.sh):
//   1. the app's log shows the session reaching FOCUSED, then STOPPING and EXITING, and a clean exit;
//   2. every key of the timeline the remote client streamed shows up in the input log (a FOCUSED
//      frame whose head and grip poses, trigger, trackpad and buttons match within tolerance);
//   3. both eye images are non-blank and differ from each other (stereo).
// Prints each finding; exits 1 naming what failed.
//
//   polyvox_xr_e2e_check --timeline F --input-log F --app-log F --eye-shots PREFIX
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "polyvox/gl/png_writer.h"
#include "polyvox/input/input_script.h"
#include "polyvox/xr/xr_math.h"

namespace {

using pv::input::HandInput;
using pv::input::InputFrame;
using pv::input::Pose;

constexpr float kPositionTolerance = 0.005f;  // metres
constexpr float kAngleTolerance = 1.0f;       // degrees
constexpr float kValueTolerance = 0.02f;

float angle_degrees(const glm::quat& a, const glm::quat& b) {
    const float d = std::fabs(glm::dot(glm::normalize(a), glm::normalize(b)));
    return glm::degrees(2.0f * std::acos(std::min(1.0f, d)));
}

// Empty when `got` matches `want`, else what differs first.
std::string pose_mismatch(const pv::input::Pose& want, const pv::input::Pose& got, const char* what) {
    const float dp = glm::distance(want.position, got.position);
    if (dp > kPositionTolerance)
        return std::string(what) + " position off by " + std::to_string(dp * 1000) + " mm";
    const float da = angle_degrees(want.orientation, got.orientation);
    if (da > kAngleTolerance)
        return std::string(what) + " orientation off by " + std::to_string(da) + " degrees";
    return "";
}

std::string hand_mismatch(const pv::input::HandInput& want, const pv::input::HandInput& got,
                          const std::string& hand) {
    if (!got.grip_valid) return hand + " grip not valid";
    if (auto m = pose_mismatch(want.grip, got.grip, (hand + " grip").c_str()); !m.empty()) return m;
    if (std::fabs(want.trigger - got.trigger) > kValueTolerance)
        return hand + " trigger " + std::to_string(got.trigger) + " not " + std::to_string(want.trigger);
    if (glm::distance(want.trackpad, got.trackpad) > kValueTolerance)
        return hand + " trackpad (" + std::to_string(got.trackpad.x) + ", " + std::to_string(got.trackpad.y) +
               ")";
    if (want.trackpad_touch != got.trackpad_touch) return hand + " trackpad touch";
    if (want.trackpad_click != got.trackpad_click) return hand + " trackpad click";
    if (want.grip_click != got.grip_click) return hand + " grip click";
    if (want.menu_click != got.menu_click) return hand + " menu click";
    return "";
}

// What differs between the scripted state and a logged frame: head, left and right judged apart, so
// the nearest frame can be reported by how few parts differ.
std::vector<std::string> frame_mismatches(const pv::input::InputFrame& want,
                                          const pv::input::InputFrame& got) {
    if (!got.focused) return {"not focused"};
    std::vector<std::string> out;
    if (!got.head_valid)
        out.push_back("head not valid");
    else if (auto m = pose_mismatch(want.head, got.head, "head"); !m.empty())
        out.push_back(m);
    if (auto m = hand_mismatch(want.hands[0], got.hands[0], "left"); !m.empty()) out.push_back(m);
    if (auto m = hand_mismatch(want.hands[1], got.hands[1], "right"); !m.empty()) out.push_back(m);
    return out;
}

bool check_log(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        std::cout << "FAIL cannot read the app log " << path << '\n';
        return false;
    }
    std::stringstream text;
    text << in.rdbuf();
    const std::string log = text.str();
    bool ok = true;
    for (const char* want : {"-> FOCUSED", "-> STOPPING", "session ended", "-> EXITING", "clean exit"}) {
        const bool found = log.find(want) != std::string::npos;
        std::cout << (found ? "ok   " : "FAIL ") << "app log has \"" << want << "\"\n";
        ok = ok && found;
    }
    const size_t focused = log.find("-> FOCUSED"), stopping = log.find("-> STOPPING"),
                 exiting = log.find("-> EXITING");
    if (ok && !(focused < stopping && stopping < exiting)) {
        std::cout << "FAIL the states came out of order (FOCUSED, STOPPING, EXITING expected)\n";
        ok = false;
    }
    return ok;
}

bool check_eyes(const std::string& prefix) {
    std::vector<uint8_t> eyes[2];
    bool ok = true;
    for (int e = 0; e < 2; ++e) {
        const std::string path = prefix + (e == 0 ? "-left.png" : "-right.png");
        pv::gl::PngImage image;
        try {
            image = pv::gl::read_png_rgba8(path);
        } catch (const std::exception& ex) {
            std::cout << "FAIL " << ex.what() << '\n';
            return false;
        }
        // Non-blank: the commonest colour (the background) leaves a good share of other pixels, and
        // there are many distinct colours (the shaded scene and the grid, not one flat clear).
        std::map<uint32_t, size_t> counts;
        for (size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
            uint32_t c;
            std::memcpy(&c, &image.rgba[i], 4);
            ++counts[c];
        }
        size_t top = 0;
        for (const auto& [c, n] : counts) top = std::max(top, n);
        const size_t total = image.rgba.size() / 4;
        const double other = total ? 1.0 - double(top) / double(total) : 0.0;
        const bool eye_ok = total > 0 && other > 0.05 && counts.size() > 50;
        std::cout << (eye_ok ? "ok   " : "FAIL ") << path << ": " << image.width << "x" << image.height
                  << ", " << counts.size() << " colours, " << int(other * 100) << " % not background\n";
        ok = ok && eye_ok;
        eyes[e] = std::move(image.rgba);
    }
    if (ok && eyes[0] == eyes[1]) {
        std::cout << "FAIL the two eyes are identical (no stereo offset)\n";
        return false;
    }
    return ok;
}

}  // namespace

int main(int argc, char** argv) {
    std::map<std::string, std::string> args;
    for (int i = 1; i + 1 < argc; i += 2) args[argv[i]] = argv[i + 1];
    for (const char* need : {"--timeline", "--input-log", "--app-log", "--eye-shots"})
        if (!args.count(need)) {
            std::cerr
                << "usage: polyvox_xr_e2e_check --timeline F --input-log F --app-log F --eye-shots PREFIX\n";
            return 2;
        }
    bool ok = check_log(args["--app-log"]);
    try {
        const auto timeline = pv::input::InputTimeline::load(args["--timeline"]);
        const auto log = pv::input::load_input_log(args["--input-log"]);
        size_t focused = 0;
        for (const auto& e : log) focused += e.frame.focused;
        std::cout << "input log: " << log.size() << " frames, " << focused << " focused\n";
        int index = 0;
        for (const auto& key : timeline.keys()) {
            size_t matches = 0, fewest = 99;
            std::string nearest = "no focused frame";
            for (const auto& e : log) {
                const auto m = frame_mismatches(key.state, e.frame);
                if (m.empty()) {
                    ++matches;
                } else if (e.frame.focused && m.size() < fewest) {
                    fewest = m.size();
                    nearest = "frame " + std::to_string(e.frame.frame) + ":";
                    for (const auto& part : m) nearest += " " + part + ";";
                }
            }
            std::cout << (matches ? "ok   " : "FAIL ") << "key " << index << " (t " << key.t << " s) seen in "
                      << matches << " frames" << (matches ? "" : "; nearest " + nearest) << '\n';
            ok = ok && matches > 0;
            ++index;
        }
    } catch (const std::exception& e) {
        std::cout << "FAIL " << e.what() << '\n';
        ok = false;
    }
    ok = check_eyes(args["--eye-shots"]) && ok;
    std::cout << (ok ? "PASS" : "FAIL") << ": end-to-end run against the OpenXR runtime\n";
    return ok ? 0 : 1;
}
