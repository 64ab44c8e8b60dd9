#include "polyvox/voxel_state/node_images.h"

#include <stdexcept>
#include <string>

namespace pv {

NodeImageWriter::NodeImageWriter(VoxelState& state) : state_(state) {
    write_images_ =
        state.runtime().kernel(state.runtime().program_from_file("journal.cl"), "journal_write_images");
}

void NodeImageWriter::write(const std::vector<pv_journal_entry>& images,
                            const std::vector<pv_heap_set>& heap) {
    if (heap.size() != state_.heap_sets())
        throw std::invalid_argument("node images: a heap of " + std::to_string(heap.size()) +
                                    " sets for a state of " + std::to_string(state_.heap_sets()));
    for (const pv_journal_entry& image : images)
        if (image.node >= state_.capacity())
            throw std::invalid_argument("node images: node " + std::to_string(image.node) +
                                        " is past the capacity (" + std::to_string(state_.capacity()) +
                                        " nodes)");
    cl::Runtime& rt = state_.runtime();
    if (!images.empty()) {
        cl::Buffer staged =
            rt.buffer(sizeof(pv_journal_entry) * images.size(), "node images", CL_MEM_READ_ONLY);
        rt.write(staged.get(), 0, sizeof(pv_journal_entry) * images.size(), images.data());
        const auto count = static_cast<uint32_t>(images.size());
        cl::set_args(write_images_.get(), state_.data_buffer(), staged, count, state_.dirty_pages());
        rt.run(write_images_.get(), count, "journal_write_images");
        state_.pages_marked();
    }
    rt.write(state_.heap_buffer(), 0, sizeof(pv_heap_set) * heap.size(), heap.data());
}

std::vector<pv_heap_set> read_heap(const VoxelState& state) {
    std::vector<pv_heap_set> heap(state.heap_sets());
    state.runtime().read(state.heap_buffer(), 0, sizeof(pv_heap_set) * heap.size(), heap.data());
    return heap;
}

}  // namespace pv
