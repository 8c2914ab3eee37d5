#include "mesh/schedule.hpp"

#include <algorithm>
#include <atomic>
#include <memory>

#include <tbb/task_group.h>

namespace imp {

namespace {

// A layer has at least one brick, so a count at 0 means all its bricks are done;
// the last decrement publishes their work to whoever reads the 0.
struct LayerState {
    std::size_t begin = 0, end = 0;        // its bricks
    std::atomic<std::size_t> evaluations_left{0};
    std::atomic<std::size_t> meshes_left{0};
    std::atomic<bool> meshing{false};     // its meshing has been started
    std::atomic<bool> released{false};    // its values have been given back
    bool evaluated() const { return evaluations_left == 0; }
    bool meshed() const { return meshes_left == 0; }
};

class LayerSchedule {
public:
    LayerSchedule(std::span<const std::size_t> begins, std::size_t brick_count, LayerWork& work)
        : work_(work), count_(begins.size()), layers_(std::make_unique<LayerState[]>(begins.size())) {
        for (std::size_t l = 0; l < count_; ++l) {
            LayerState& layer = layers_[l];
            layer.begin = begins[l];
            layer.end = l + 1 < count_ ? begins[l + 1] : brick_count;
            layer.evaluations_left = layer.meshes_left = layer.end - layer.begin;
        }
    }

    void run() {
        for (std::size_t l = 0; l < std::min(count_, kLayersAhead); ++l) start_evaluating(l);
        tasks_.wait();
    }

private:
    void start_evaluating(std::size_t l) {
        const LayerState& layer = layers_[l];
        for (std::size_t at = layer.begin; at < layer.end; ++at) {
            tasks_.run([this, l, at] {
                work_.evaluate(at);
                if (--layers_[l].evaluations_left == 0) {
                    if (l > 0) start_meshing_if_ready(l - 1);
                    start_meshing_if_ready(l);
                }
            });
        }
    }

    // Called as each of layers l and l + 1 is evaluated: whichever call finds both
    // done starts the meshing, once.
    void start_meshing_if_ready(std::size_t l) {
        LayerState& layer = layers_[l];
        const bool above_done = l + 1 == count_ || layers_[l + 1].evaluated();
        if (!layer.evaluated() || !above_done || layer.meshing.exchange(true)) return;
        for (std::size_t at = layer.begin; at < layer.end; ++at) {
            tasks_.run([this, l, at] {
                work_.mesh(at);
                if (--layers_[l].meshes_left == 0) layer_meshed(l);
            });
        }
    }

    void layer_meshed(std::size_t l) {
        release_if_done(l);
        if (l + 1 < count_) release_if_done(l + 1);
    }

    // Called as each of layers l - 1 and l is meshed: whichever call finds both done
    // releases layer l, once, and starts the evaluation that reuses its memory.
    void release_if_done(std::size_t l) {
        LayerState& layer = layers_[l];
        const bool below_done = l == 0 || layers_[l - 1].meshed();
        if (!layer.meshed() || !below_done || layer.released.exchange(true)) return;
        work_.release(layer.begin, layer.end);
        if (l + kLayersAhead < count_) start_evaluating(l + kLayersAhead);
    }

    LayerWork& work_;
    std::size_t count_;
    std::unique_ptr<LayerState[]> layers_;
    tbb::task_group tasks_;
};

}  // namespace

void run_layers(std::span<const std::size_t> layer_begins, std::size_t brick_count, LayerWork& work) {
    if (layer_begins.empty()) return;
    LayerSchedule(layer_begins, brick_count, work).run();
}

}  // namespace imp
