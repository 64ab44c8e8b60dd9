#include "polyvox/interchange/engine.h"

#include "polyvox/interchange/layer_stroke.h"
#include "polyvox/interchange/scene_rules.h"

#include "polyvox/core/finite.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "polyvox/core/overloaded.h"
#include "polyvox/voxel_state/free_lists.h"
#include "polyvox/voxel_state/validator.h"
#include "polyvox/voxel_state/voxel_lookup.h"

namespace pv::interchange {
namespace {

CommandResult failed(std::string why) {
    CommandResult r;
    r.ok = false;
    r.error = std::move(why);
    return r;
}

// Distance from p to the cube of leaf voxel v ([v, v + 1) on each axis), in voxels.
float distance_to_voxel(glm::vec3 p, glm::ivec3 v) {
    const glm::vec3 lo(v);
    return glm::length(p - glm::clamp(p, lo, lo + 1.0f));
}

DroppedColour dropped(const Layer& layer, glm::ivec3 voxel, const VoxelSample& s) {
    return DroppedColour{.layer = layer.id, .voxel = voxel, .rgba = s.rgba, .colour = s.colour};
}

std::optional<DroppedColour> colour_in_layer(const VoxelState& state, const Layer& layer, glm::vec3 world) {
    const glm::vec3 p = layer_from_world(layer, world);
    // Far outside the cube no voxel is near, and the index would not fit an int.
    const float side = std::ldexp(1.0f, static_cast<int>(state.depth(layer.svo)));
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(p[a]) || p[a] < -1.0f || p[a] > side + 1.0f) return std::nullopt;
    const glm::ivec3 base(glm::floor(p));
    if (const auto s = sample_voxel(state, layer.svo, base); s && s->filled) return dropped(layer, base, *s);

    struct Candidate {
        glm::ivec3 voxel;
        float distance;         // to the voxel's cube
        float centre_distance;  // breaks ties between voxels touching the point equally
    };
    std::vector<Candidate> near;
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const glm::ivec3 v = base + glm::ivec3(dx, dy, dz);
                const float d = distance_to_voxel(p, v);
                if (v != base && d <= kDropperReachVoxels)
                    near.push_back({v, d, glm::length(p - (glm::vec3(v) + 0.5f))});
            }
    std::stable_sort(near.begin(), near.end(), [](const Candidate& a, const Candidate& b) {
        return a.distance != b.distance ? a.distance < b.distance : a.centre_distance < b.centre_distance;
    });
    std::vector<glm::ivec3> voxels;
    for (const Candidate& c : near) voxels.push_back(c.voxel);
    const std::vector<std::optional<VoxelSample>> samples = sample_voxels(state, layer.svo, voxels);
    for (size_t i = 0; i < samples.size(); ++i)
        if (samples[i] && samples[i]->filled) return dropped(layer, voxels[i], *samples[i]);
    return std::nullopt;
}

}  // namespace

Engine::Engine(cl::Runtime& runtime, const EngineDesc& desc)
    : state_(runtime, desc.voxel_state),
      executer_(state_),
      node_images_(state_),
      memory_(state_),
      policy_(desc.memory),
      history_(desc.history_bytes) {}

std::optional<std::string> Engine::finish_stroke() {
    if (!history_.stroke_open()) return std::nullopt;
    const bool changed =
        history_.end_stroke(state_.read_nodes(history_.touched()), read_heap(state_), state_.layout_epoch());
    const std::optional<LayerId> layer = stroke_layer_;
    stroke_layer_.reset();
    // A cull during the stroke cleared its journal with the history: what it changed is unknown,
    // and it did paint (the cull made room for it).
    const bool culled = stroke_culled_;
    stroke_culled_ = false;
    if (changed || culled || !layer) return std::nullopt;
    const Layer* l = find(*layer);
    return "the stroke changed no voxel of layer " + (l ? "\"" + l->name + "\"" : to_string(*layer)) +
           " (was it outside the layer, or a tool that had nothing to act on?)";
}

std::optional<std::string> Engine::grow_if_low() {
    const MemoryReport before = memory_.report();
    if (before.level == MemoryLevel::kOk) return std::nullopt;
    const GrowResult grown = memory_.grow(policy_);
    if (grown.grown) {
        const MemoryReport after = memory_.report();
        char line[160];
        std::snprintf(line, sizeof line, "memory was %s: the painting's buffer grew from %.1f to %.1f MiB",
                      to_string(before.level), double(before.capacity_bytes) / (1 << 20),
                      double(after.capacity_bytes) / (1 << 20));
        return std::string(line);
    }
    return "memory is " + std::string(to_string(before.level)) + " and the buffer cannot grow (" +
           grown.reason +
           "): a large stroke may halve a layer's resolution and clear the undo history; save your work";
}

std::optional<std::string> Engine::end_stroke() {
    try {
        return finish_stroke();
    } catch (const std::exception& e) {
        return std::string("the stroke's undo record was lost: ") + e.what();
    }
}

void Engine::record_layer_change(const Layer& before, const Layer& after) {
    history_.push(LayerChangeRecord{before, after});
}

bool Engine::apply_stroke_exactly(const StrokeRecord& stroke, bool forwards) {
    if (stroke.layout_epoch == kNoLayoutEpoch || stroke.layout_epoch != state_.layout_epoch()) return false;
    const std::vector<NodeImage>& now = forwards ? stroke.before : stroke.after;
    const std::vector<NodeImage>& wanted = forwards ? stroke.after : stroke.before;
    const std::vector<pv_heap_set>& heap_now = forwards ? stroke.heap_before : stroke.heap_after;
    // The state must be exactly the record's other end: the heap and every written node.
    const std::vector<pv_heap_set> heap = read_heap(state_);
    if (heap.size() != heap_now.size() ||
        std::memcmp(heap.data(), heap_now.data(), sizeof(pv_heap_set) * heap.size()))
        return false;
    std::vector<uint32_t> indices;
    indices.reserve(now.size());
    for (const NodeImage& i : now) indices.push_back(i.index);
    const std::vector<pv_node> current = state_.read_nodes(indices);
    for (size_t i = 0; i < now.size(); ++i)
        if (std::memcmp(&current[i], &now[i].node, sizeof(pv_node)) != 0) return false;
    std::vector<pv_journal_entry> images(wanted.size());
    for (size_t i = 0; i < wanted.size(); ++i) images[i] = {wanted[i].index, wanted[i].node};
    node_images_.write(images, forwards ? stroke.heap_after : stroke.heap_before);
    return true;
}

void Engine::apply_entry(const HistoryEntry& entry, bool forwards) {
    if (const auto* stroke = std::get_if<StrokeRecord>(&entry)) {
        if (apply_stroke_exactly(*stroke, forwards)) {
            ++totals_.history_exact;
            return;
        }
    }
    if (!std::holds_alternative<LayerChangeRecord>(entry)) ++totals_.history_rebuilt;
    VoxelStateSnapshot s = state_.snapshot();
    // Free nodes' images are left out: the rebuilt free lists rewrite every free node.
    const auto write = [&](const std::vector<NodeImage>& images) {
        for (const NodeImage& i : images)
            if (i.node.meta != PV_META_FREE) s.nodes[i.index] = i.node;
    };
    if (const auto* stroke = std::get_if<StrokeRecord>(&entry)) {
        write(forwards ? stroke->after : stroke->before);
    } else if (const auto* layer = std::get_if<LayerRecord>(&entry)) {
        // Forwards for a creation, or backwards for a deletion: the layer is (back) in the scene.
        const bool present = layer->created == forwards;
        if (present) {
            write(layer->tree);
            s.heads[layer->layer.svo.slot] = layer->root;
        } else {
            s.heads[layer->layer.svo.slot] = PV_NONE;
        }
    }
    if (!std::holds_alternative<LayerChangeRecord>(entry)) {
        rebuild_free_lists(s);
        state_.restore(s);
    }
    if (const auto* layer = std::get_if<LayerRecord>(&entry)) {
        const bool present = layer->created == forwards;
        std::erase_if(layers_, [&](const Layer& l) { return l.id == layer->layer.id; });
        if (present) {
            state_.set_depth(layer->layer.svo, layer->depth);
            layers_.push_back(layer->layer);
            std::sort(layers_.begin(), layers_.end(),
                      [](const Layer& a, const Layer& b) { return a.id < b.id; });
            selected_ = layer->layer.id;
        } else if (selected_ == layer->layer.id) {
            selected_ = layers_.empty() ? std::nullopt : std::optional<LayerId>(layers_.back().id);
        }
    } else if (const auto* change = std::get_if<LayerChangeRecord>(&entry)) {
        if (Layer* l = find(change->after.id)) *l = forwards ? change->after : change->before;
    }
}

CommandResult Engine::undo() {
    finish_stroke();
    std::optional<HistoryEntry> entry = history_.take_undo();
    if (!entry) return failed("nothing to undo");
    apply_entry(*entry, false);
    history_.push_redo(std::move(*entry));
    return CommandResult{};
}

CommandResult Engine::redo() {
    finish_stroke();
    std::optional<HistoryEntry> entry = history_.take_redo();
    if (!entry) return failed("nothing to redo");
    apply_entry(*entry, true);
    history_.push_undone(std::move(*entry));
    return CommandResult{};
}

Layer* Engine::find(LayerId id) {
    for (Layer& l : layers_)
        if (l.id == id) return &l;
    return nullptr;
}

const Layer* Engine::layer(LayerId id) const {
    for (const Layer& l : layers_)
        if (l.id == id) return &l;
    return nullptr;
}

std::string Engine::rename_layer(LayerId id, const std::string& name) {
    if (const std::string why = rules::check_layer_name(name); !why.empty()) return why;
    for (Layer& l : layers_)
        if (l.id == id) {
            l.name = name;
            return "";
        }
    return "there is no layer " + std::to_string(id.value);
}

void Engine::replace_layers(std::vector<Layer> layers, std::optional<LayerId> selected, const Brush& brush) {
    next_id_ = 0;
    for (const Layer& l : layers) {
        state_.root(l.svo);  // throws for a slot without an SVO
        next_id_ = std::max(next_id_, l.id.value + 1);
    }
    layers_ = std::move(layers);
    history_.clear();  // the records name nodes of the painting that was replaced
    last_moved_.reset();
    selected_ = selected && layer(*selected) ? selected
                : layers_.empty()            ? std::nullopt
                                             : std::optional<LayerId>(layers_.front().id);
    brush_ = brush;
}

std::optional<DroppedColour> Engine::colour_at(glm::vec3 world_point) const {
    if (!finite(world_point)) return std::nullopt;
    std::vector<const Layer*> order;
    if (const Layer* s = selected_ ? layer(*selected_) : nullptr) order.push_back(s);
    for (const Layer& l : layers_)
        if (!selected_ || l.id != *selected_) order.push_back(&l);
    for (const Layer* l : order)
        if (l->visible)
            if (std::optional<DroppedColour> found = colour_in_layer(state_, *l, world_point)) return found;
    return std::nullopt;
}

CommandResult Engine::paint(const PaintSegment& segment) {
    if (damaged())
        return failed("paint: painting is stopped because the painting may be damaged (" + damage_ +
                      "); save it under a new name and restart PolyVox");
    Layer* layer = find(segment.layer);
    if (!layer) return failed("paint: there is no layer " + to_string(segment.layer));
    if (!finite(segment.p0) || !finite(segment.p1) || !finite(segment.orientation) ||
        !std::isfinite(segment.weight))
        return failed(
            "paint: the segment has a NaN or infinite position, orientation or weight (a lost pose?)");
    if (std::abs(glm::length(segment.orientation) - 1.0f) > kMaxQuaternionNormError)
        return failed("paint: the segment's orientation is not a unit quaternion (length " +
                      std::to_string(glm::length(segment.orientation)) + ")");
    CommandResult result;
    std::vector<pv_stroke> strokes = layer_strokes(*layer, segment);
    if (segment.phase == PV_PHASE_BEGIN || !history_.stroke_open() || stroke_layer_ != segment.layer) {
        if (const auto w = finish_stroke()) result.warnings.push_back(*w);
        history_.begin_stroke(state_.layout_epoch());
        stroke_layer_ = segment.layer;
    }
    for (pv_stroke& s : strokes) {
        PaintResult r;
        try {
            r = paint_segment(executer_, memory_, layer->svo, segment.brush.tool, s, policy_);
        } catch (const StrokeError& e) {
            return failed(std::string("paint: ") + e.what());
        } catch (const ToolBuildError& e) {
            return failed(e.what());
        }
        result.growths += static_cast<uint32_t>(r.growths.size());
        result.culls += static_cast<uint32_t>(r.culls.size());
        result.warnings.insert(result.warnings.end(), r.warnings.begin(), r.warnings.end());
        // A cull made the layer's voxels larger: keep it where it was in the world, and express
        // the rest of this command's strokes at the new depth.
        if (!r.culls.empty()) {
            layer->voxel_size *= std::ldexp(1.0f, static_cast<int>(r.culls.size()));
            for (pv_stroke& later : strokes)
                if (&later != &s) later = rescale_for_depth(later, static_cast<uint32_t>(r.culls.size()));
        }
        if (r.outcome == SegmentOutcome::kRefused) {
            result.ok = false;
            result.error = r.warnings.empty() ? "the segment was refused" : r.warnings.back();
            ++totals_.refused;
            return result;
        }
        if (r.outcome == SegmentOutcome::kApplied) ++result.segments_applied;
        // A segment that changed no voxel may still have allocated and freed nodes on the way:
        // its journal belongs to the stroke's record too, or an exact undo would miss those links.
        if (r.outcome == SegmentOutcome::kApplied ||
            (r.outcome == SegmentOutcome::kUnchanged && r.stats.journal_entries > 0))
            history_.add_segment(executer_.last_journal());
        if (!r.culls.empty()) {
            // Culled nodes are not in any journal: the records before this point no longer match.
            history_.clear();
            history_.begin_stroke(state_.layout_epoch());
            stroke_culled_ = true;
            result.warnings.push_back("the undo history was cleared: memory ran out and detail was culled");
        }
    }
    if (segment.phase == PV_PHASE_END)
        if (const auto w = finish_stroke()) result.warnings.push_back(*w);
    return result;
}

CommandResult Engine::run(const Command& command) {
    const auto start = std::chrono::steady_clock::now();
    ++totals_.commands;
    try {
        CommandResult result = run_checked(command);
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (std::holds_alternative<PaintSegment>(command)) {
            totals_.segments += result.segments_applied;
            totals_.segment_seconds += result.seconds;
        }
        return result;
    } catch (const VoxelStateDamaged& e) {
        // Check the buffers, and refuse to paint on: a half-applied segment must not be built on.
        std::string check;
        try {
            const ValidationReport report = validate(state_.snapshot());
            check = report.ok() ? "the validator found no fault"
                                : "the validator says: " + report.violations.front();
        } catch (const std::exception& v) {
            check = std::string("the validator could not run: ") + v.what();
        }
        damage_ = std::string(e.what()) + "; " + check;
        CommandResult r = failed(describe(command) + ": " + damage_);
        r.damaged = true;
        return r;
    } catch (const std::exception& e) {
        // A device error (rolled back), an allocation failure, anything else: the command failed,
        // the session goes on.
        stroke_layer_.reset();
        return failed(describe(command) + ": " + e.what());
    }
}

CommandResult Engine::run_checked(const Command& command) {
    const bool is_paint = std::holds_alternative<PaintSegment>(command);
    std::optional<std::string> ended;
    if (!is_paint) ended = finish_stroke();
    const TransformLayer* move = std::get_if<TransformLayer>(&command);
    if (!move || last_moved_ != move->layer) last_moved_.reset();
    CommandResult result = std::visit(
        Overloaded{
            [&](const PaintSegment& c) { return paint(c); },
            [&](const CreateLayer& c) {
                // The scene file's rules (scene_rules.h): what the Engine holds can always be saved.
                if (std::string why = rules::check_layer_name(c.name); !why.empty())
                    return failed("new layer: " + why);
                if (std::string why =
                        rules::check_placement(c.position, c.orientation, c.voxel_size, c.depth);
                    !why.empty())
                    return failed("new layer: " + why);
                Layer l;
                try {
                    l.svo = state_.create_svo(c.depth);
                } catch (const std::exception& e) {
                    return failed(std::string("new layer: ") + e.what());
                }
                l.id = LayerId{next_id_++};
                l.name = c.name.empty() ? "Layer " + std::to_string(l.id.value + 1) : c.name;
                l.position = c.position;
                l.orientation = glm::normalize(c.orientation);
                l.voxel_size = c.voxel_size;
                layers_.push_back(l);
                selected_ = l.id;
                const uint32_t root = state_.root(l.svo);
                history_.push(
                    LayerRecord{true, l, c.depth, root, {{root, state_.read_nodes({root}).front()}}});
                return CommandResult{};
            },
            [&](const DeleteLayer& c) {
                Layer* l = find(c.layer);
                if (!l) return failed("delete layer: there is no layer " + to_string(c.layer));
                // Keep the whole tree, so that undo brings the layer back as it was.
                LayerRecord record{false, *l, state_.depth(l->svo), state_.root(l->svo), {}};
                const VoxelStateSnapshot s = state_.snapshot();
                std::vector<uint32_t> stack{record.root};
                while (!stack.empty()) {
                    const uint32_t n = stack.back();
                    stack.pop_back();
                    record.tree.push_back({n, s.nodes[n]});
                    for (uint32_t child : s.nodes[n].child)
                        if (child != PV_NONE) stack.push_back(child);
                }
                history_.push(std::move(record));
                state_.delete_svo(l->svo);
                std::erase_if(layers_, [&](const Layer& x) { return x.id == c.layer; });
                if (selected_ == c.layer)
                    selected_ = layers_.empty() ? std::nullopt : std::optional<LayerId>(layers_.back().id);
                return CommandResult{};
            },
            [&](const SelectLayer& c) {
                if (!find(c.layer)) return failed("select layer: there is no layer " + to_string(c.layer));
                selected_ = c.layer;
                return CommandResult{};
            },
            [&](const TransformLayer& c) {
                Layer* l = find(c.layer);
                if (!l) return failed("move layer: there is no layer " + to_string(c.layer));
                if (std::string why =
                        rules::check_placement(c.position, c.orientation, c.voxel_size, state_.depth(l->svo));
                    !why.empty())
                    return failed("move layer: " + why);
                const Layer before = *l;
                l->position = c.position;
                l->orientation = glm::normalize(c.orientation);
                l->voxel_size = c.voxel_size;
                if (last_moved_ == c.layer && history_.merge_layer_change(*l)) return CommandResult{};
                record_layer_change(before, *l);
                last_moved_ = c.layer;
                return CommandResult{};
            },
            [&](const SetLayerVisible& c) {
                Layer* l = find(c.layer);
                if (!l) return failed("show/hide layer: there is no layer " + to_string(c.layer));
                const Layer before = *l;
                l->visible = c.visible;
                record_layer_change(before, *l);
                return CommandResult{};
            },
            [&](const SetMirror& c) {
                Layer* l = find(c.layer);
                if (!l) return failed("mirror: there is no layer " + to_string(c.layer));
                if (c.plane && (!finite(c.plane->point) || !finite(c.plane->normal)))
                    return failed("mirror: the plane is not finite");
                if (c.plane && glm::length(c.plane->normal) < 1e-6f)
                    return failed("mirror: the plane's normal is zero");
                const Layer before = *l;
                l->mirror = c.plane;
                record_layer_change(before, *l);
                return CommandResult{};
            },
            [&](const SetRadial& c) {
                Layer* l = find(c.layer);
                if (!l) return failed("radial symmetry: there is no layer " + to_string(c.layer));
                if (c.radial.copies < 1 || c.radial.copies > kMaxRadialCopies)
                    return failed("radial symmetry: " + std::to_string(c.radial.copies) + " copies (1 to " +
                                  std::to_string(kMaxRadialCopies) + ")");
                if (!finite(c.radial.point) || !finite(c.radial.axis) || glm::length(c.radial.axis) < 1e-6f)
                    return failed("radial symmetry: the axis is not finite or is zero");
                const Layer before = *l;
                l->radial = c.radial;
                record_layer_change(before, *l);
                return CommandResult{};
            },
            [&](const SetBrush& c) {
                if (std::string why = rules::check_tool_name(c.brush.tool); !why.empty())
                    return failed("brush: " + why);
                if (std::string why = rules::check_brush_extent(c.brush.extent); !why.empty())
                    return failed("brush: " + why);
                if (c.brush.shape != PV_TIP_ELLIPSOID && c.brush.shape != PV_TIP_BOX)
                    return failed("brush: the tip shape " + std::to_string(c.brush.shape) + " is unknown");
                if (!finite(c.brush.colour) || !finite(c.brush.params))
                    return failed("brush: the colour or the tool's parameters are not finite");
                brush_ = c.brush;
                return CommandResult{};
            },
            [&](const Undo&) { return undo(); }, [&](const Redo&) { return redo(); },
            // Files belong to the application (polyvox_scene sits above the Engine: scene_io.h).
        },
        command);
    if (ended) result.warnings.insert(result.warnings.begin(), *ended);
    return result;
}

}  // namespace pv::interchange
