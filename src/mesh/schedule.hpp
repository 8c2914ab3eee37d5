#pragma once
// The order in which bricks are evaluated and meshed, layer by layer of z, as a graph
// of TBB tasks.
//
// Layer l is meshed once layers l and l + 1 are evaluated (a brick reads the values
// of its neighbours above). Its values are done with once layers l - 1 and l are
// meshed (l - 1 reads them too); then layer l + kLayersAhead is evaluated, in the
// memory they leave, so that only a few layers hold values at a time. The layers run
// as tasks that start one another as they finish, with no barrier between layers: a
// thread held up by one brick (a slow fault on fresh memory, a brick with many
// triangles) leaves the others work from the next layers.

#include <cstddef>
#include <span>

namespace imp {

inline constexpr std::size_t kLayersAhead = 4;

// What the schedule runs, on worker threads, maybe at once for different bricks.
class LayerWork {
public:
    virtual ~LayerWork() = default;
    virtual void evaluate(std::size_t brick) = 0;
    virtual void mesh(std::size_t brick) = 0;   // once its layer and the one above are evaluated
    // Bricks [begin, end), one layer, are meshed and so is the layer below: their
    // values are done with.
    virtual void release(std::size_t begin, std::size_t end) = 0;
};

// The bricks are numbered layer by layer: layer l holds [layer_begins[l],
// layer_begins[l + 1]), the last up to brick_count. Runs on TBB, in the caller's task
// arena, and returns once every brick is meshed and every layer released. An
// exception thrown by the work stops the rest and comes out here.
void run_layers(std::span<const std::size_t> layer_begins, std::size_t brick_count, LayerWork& work);

}  // namespace imp
