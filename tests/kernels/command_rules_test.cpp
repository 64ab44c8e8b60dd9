// The Engine refuses, at the command, what the scene writer would refuse at save: a state the
// Engine accepted could not be saved, and the whole save failed with the good strokes in it.
// Each bad command below is refused with a reason, and the painting saves and reopens afterwards.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>

#include "polyvox/interchange/engine.h"
#include "polyvox/interchange/scene_io.h"
#include "support/test_runtime.h"

namespace pv::interchange {
namespace {

CreateLayer layer_named(std::string name, float voxel_size = 0.01f, uint32_t depth = 6) {
    CreateLayer c;
    c.name = std::move(name);
    c.voxel_size = voxel_size;
    c.depth = depth;
    return c;
}

TEST(CommandRules, WhatTheSceneWriterRefusesIsRefusedAtTheCommand) {
    Engine engine(test::runtime());
    ASSERT_TRUE(engine.run(layer_named("Canvas")).ok);
    Brush good;
    good.extent = glm::vec3(0.05f);
    ASSERT_TRUE(engine.run(SetBrush{good}).ok);
    PaintSegment dab;
    dab.layer = engine.layers().front().id;
    dab.brush = good;
    dab.p0 = dab.p1 = glm::vec3(0.3f);
    dab.phase = PV_PHASE_BEGIN;
    ASSERT_TRUE(engine.run(dab).ok);

    struct Bad {
        Command command;
        const char* reason;
    };
    Brush huge = good;
    huge.extent = glm::vec3(float(1e308));  // inf in float
    Brush path_tool = good;
    path_tool.tool = "../add";
    Brush nan_colour = good;
    nan_colour.colour.r = std::nanf("");
    const Bad bad[] = {
        {layer_named(std::string(4097, 'a')), "4097 bytes"},
        {layer_named("red\x1b[31m"), "control character"},
        {layer_named(std::string("nul\0byte", 8)), "control character"},
        {layer_named("\xC0\xAF"), "not valid UTF-8"},
        {layer_named("\xED\xA0\x80"), "not valid UTF-8"},
        {layer_named("huge", 3e38f), "voxel size"},
        {layer_named("tiny", 1e-9f), "voxel size"},
        {layer_named("wide", 1.0f, 20), "100 km"},
        {SetBrush{huge}, "tip's size"},
        {SetBrush{path_tool}, "not a tool name"},
        {SetBrush{nan_colour}, "not finite"},
        {TransformLayer{engine.layers().front().id, glm::vec3(1e6f), glm::quat(1, 0, 0, 0), 0.01f}, "100 km"},
    };
    for (const Bad& b : bad) {
        const CommandResult r = engine.run(b.command);
        EXPECT_FALSE(r.ok) << describe(b.command);
        EXPECT_NE(r.error.find(b.reason), std::string::npos) << describe(b.command) << ": " << r.error;
    }
    EXPECT_EQ(engine.layers().size(), 1u);
    EXPECT_EQ(engine.brush().extent, good.extent);

    // What stayed saves and opens.
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("polyvox_rules_" + std::to_string(::getpid()) + ".pvox");
    ASSERT_NO_THROW(save_engine_scene(engine, file.string()));
    Engine reopened(test::runtime());
    ASSERT_NO_THROW(open_scene_file(reopened, file.string()));
    EXPECT_EQ(reopened.layers().size(), 1u);
    std::filesystem::remove(file);
}

}  // namespace
}  // namespace pv::interchange
