#include "polyvox/voxel_state/validator.h"

#include <sstream>

namespace pv {
namespace {

// Who holds each node, so that the second claimant can be named in the message.
struct Owner {
    enum Kind : uint8_t { kNobody, kTree, kFreeList } kind = kNobody;
    uint32_t which = 0;   // SVO slot or heap set
    uint32_t parent = 0;  // for kTree: parent node (PV_NONE for a root)
    uint8_t child = 0;    // for kTree: which child slot of the parent
};

class Checker {
public:
    explicit Checker(const VoxelStateSnapshot& s) : s_(s), owners_(s.nodes.size()) {}

    ValidationReport run() {
        for (uint32_t set = 0; set < s_.heap.size(); ++set) check_free_list(set);
        for (uint32_t slot = 0; slot < s_.heads.size(); ++slot)
            if (s_.heads[slot] != PV_NONE) check_tree(slot);
        uint64_t leaked = 0;
        uint32_t first_leak = 0;
        for (uint32_t n = 0; n < owners_.size(); ++n)
            if (owners_[n].kind == Owner::kNobody && leaked++ == 0) first_leak = n;
        if (leaked)
            report() << leaked
                     << " node(s) are neither reachable from a head nor on a free list (first: node "
                     << first_leak << ")";
        if (report_.used_nodes + report_.free_nodes != s_.nodes.size())
            report() << "used (" << report_.used_nodes << ") + free (" << report_.free_nodes
                     << ") != capacity (" << s_.nodes.size() << ")";
        if (overflow_) report_.violations.push_back("... and " + std::to_string(overflow_) + " more");
        return std::move(report_);
    }

private:
    // A sentence under construction; it is appended when the temporary dies.
    struct Line {
        Checker* owner;
        std::ostringstream text;
        ~Line() { owner->add(text.str()); }
        template <typename T>
        Line& operator<<(const T& value) {
            text << value;
            return *this;
        }
    };
    Line report() { return Line{this, {}}; }
    void add(std::string line) {
        if (report_.violations.size() < kMaxViolations)
            report_.violations.push_back(std::move(line));
        else
            ++overflow_;
    }

    std::string describe(const Owner& o) const {
        if (o.kind == Owner::kFreeList) return "on free list " + std::to_string(o.which);
        if (o.parent == PV_NONE) return "the root of SVO " + std::to_string(o.which);
        return "child " + std::to_string(o.child) + " of node " + std::to_string(o.parent) + " (SVO " +
               std::to_string(o.which) + ")";
    }

    bool in_range(uint32_t n) const { return n < s_.nodes.size(); }

    void check_free_list(uint32_t set) {
        const pv_heap_set& h = s_.heap[set];
        uint32_t count = 0, after_middle = 0;
        bool middle_seen = false;
        uint32_t previous = PV_NONE;
        for (uint32_t n = h.head; n != PV_NONE;) {
            if (!in_range(n)) {
                report() << "free list " << set << " links to node " << n << ", out of range (capacity "
                         << s_.nodes.size() << ")";
                break;
            }
            Owner& o = owners_[n];
            if (o.kind != Owner::kNobody) {
                if (o.kind == Owner::kFreeList && o.which == set)
                    report() << "free list " << set << " has a cycle: node " << n << " comes round again";
                else
                    report() << "node " << n << " is on free list " << set << " and is also " << describe(o);
                break;
            }
            o = Owner{Owner::kFreeList, set, 0, 0};
            ++report_.free_nodes;
            const pv_node& node = s_.nodes[n];
            if (node.meta != PV_META_FREE)
                report() << "node " << n << " is on free list " << set << " but its meta is "
                         << int(node.meta) << ", not FREE";
            if (node.child[PV_LINK_HEADWARD] != previous)
                report() << "node " << n << " on free list " << set << " links headward to "
                         << node.child[PV_LINK_HEADWARD] << " instead of " << previous;
            if (middle_seen) ++after_middle;
            if (n == h.middle) middle_seen = true;
            ++count;
            previous = n;
            n = node.child[PV_LINK_TAILWARD];
        }
        if (count != h.length)
            report() << "free list " << set << " says length " << h.length << " but holds " << count
                     << " links";
        if (h.length == 0) {
            if (h.head != PV_NONE || h.middle != PV_NONE)
                report() << "free list " << set << " is empty but its head or middle link is not PV_NONE";
            return;
        }
        if (!middle_seen)
            report() << "free list " << set << "'s middle link " << h.middle << " is not on its own list";
        else if (after_middle != h.after_middle)
            report() << "free list " << set << " says " << h.after_middle << " links follow the middle link "
                     << h.middle << " but " << after_middle << " do";
    }

    void check_tree(uint32_t slot) {
        const uint32_t root = s_.heads[slot];
        if (!in_range(root)) {
            report() << "SVO " << slot << "'s root " << root << " is out of range";
            return;
        }
        if (!claim(root, Owner{Owner::kTree, slot, PV_NONE, 0})) return;
        std::vector<uint32_t> stack{root};
        while (!stack.empty()) {
            const uint32_t n = stack.back();
            stack.pop_back();
            const pv_node& node = s_.nodes[n];
            if (node.meta == PV_META_FREE)
                report() << "node " << n << " is in SVO " << slot << " but marked FREE";
            for (uint8_t c = 0; c < 8; ++c) {
                const uint32_t child = node.child[c];
                if (child == PV_NONE) continue;
                if (!in_range(child)) {
                    report() << "child " << int(c) << " of node " << n << " is " << child
                             << ", out of range (capacity " << s_.nodes.size() << ")";
                    continue;
                }
                if (claim(child, Owner{Owner::kTree, slot, n, c})) stack.push_back(child);
            }
        }
    }

    // Marks a tree node; a second claim is a shared node, a cycle, or a node that is also free.
    bool claim(uint32_t n, const Owner& claimant) {
        Owner& o = owners_[n];
        if (o.kind != Owner::kNobody) {
            report() << "node " << n << " is " << describe(claimant) << " and is also " << describe(o)
                     << (o.kind == Owner::kTree && o.which == claimant.which ? " (a cycle or shared node)"
                                                                             : "");
            return false;
        }
        o = claimant;
        ++report_.used_nodes;
        return true;
    }

    const VoxelStateSnapshot& s_;
    std::vector<Owner> owners_;
    ValidationReport report_;
    uint64_t overflow_ = 0;
};

}  // namespace

std::string ValidationReport::to_string() const {
    std::string out;
    for (const std::string& v : violations) out += v + '\n';
    return out;
}

ValidationReport validate(const VoxelStateSnapshot& state) { return Checker(state).run(); }

}  // namespace pv
