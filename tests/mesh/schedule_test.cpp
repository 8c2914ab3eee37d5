// The layer schedule (mesh/schedule.hpp): each brick is evaluated and meshed once, a
// layer is meshed only once it and the layer above are evaluated, released only once
// it and the layer below are meshed, and no more than kLayersAhead layers hold values
// at a time.

#include <gtest/gtest.h>

#include <mutex>
#include <stdexcept>
#include <vector>

#include <tbb/task_arena.h>

#include "mesh/schedule.hpp"

namespace imp {
namespace {

// Checks every call against the rules, under one lock.
class Recorder final : public LayerWork {
public:
    explicit Recorder(std::vector<std::size_t> sizes) {
        for (std::size_t l = 0; l < sizes.size(); ++l) {
            begins.push_back(layer_of_brick.size());
            layer_of_brick.insert(layer_of_brick.end(), sizes[l], l);
        }
        evaluated.assign(layer_of_brick.size(), false);
        meshed.assign(layer_of_brick.size(), false);
        released.assign(sizes.size(), false);
        started.assign(sizes.size(), false);
    }

    void evaluate(std::size_t brick) override {
        std::lock_guard lock(mutex);
        EXPECT_FALSE(evaluated[brick]);
        evaluated[brick] = true;
        const std::size_t l = layer_of_brick[brick];
        if (!started[l]) {
            started[l] = true;
            ++holding;
            most_holding = std::max(most_holding, holding);
        }
    }

    void mesh(std::size_t brick) override {
        std::lock_guard lock(mutex);
        EXPECT_FALSE(meshed[brick]);
        const std::size_t l = layer_of_brick[brick];
        EXPECT_TRUE(layer_done(evaluated, l)) << "layer " << l << " meshed before it was evaluated";
        if (l + 1 < released.size()) {
            EXPECT_TRUE(layer_done(evaluated, l + 1)) << "layer " << l << " meshed before the one above was evaluated";
        }
        meshed[brick] = true;
    }

    void release(std::size_t begin, std::size_t end) override {
        std::lock_guard lock(mutex);
        const std::size_t l = layer_of_brick[begin];
        EXPECT_EQ(begin, begins[l]);
        EXPECT_EQ(end, l + 1 < begins.size() ? begins[l + 1] : layer_of_brick.size());
        EXPECT_FALSE(released[l]);
        EXPECT_TRUE(layer_done(meshed, l));
        if (l > 0) {
            EXPECT_TRUE(layer_done(meshed, l - 1)) << "layer " << l << " released before the one below was meshed";
        }
        released[l] = true;
        --holding;
    }

    bool layer_done(const std::vector<bool>& done, std::size_t l) const {
        for (std::size_t b = 0; b < layer_of_brick.size(); ++b)
            if (layer_of_brick[b] == l && !done[b]) return false;
        return true;
    }

    std::mutex mutex;
    std::vector<std::size_t> begins, layer_of_brick;
    std::vector<bool> evaluated, meshed, released, started;
    std::size_t holding = 0, most_holding = 0;
};

TEST(Schedule, RunsEveryBrickOnceInLayerOrder) {
    for (int threads : {1, 2}) {
        Recorder work({3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5});
        tbb::task_arena arena(threads);
        arena.execute([&] { run_layers(work.begins, work.layer_of_brick.size(), work); });
        for (std::size_t b = 0; b < work.layer_of_brick.size(); ++b) {
            EXPECT_TRUE(work.evaluated[b]) << b;
            EXPECT_TRUE(work.meshed[b]) << b;
        }
        for (std::size_t l = 0; l < work.released.size(); ++l) {
            EXPECT_TRUE(work.released[l]) << l;
        }
        EXPECT_EQ(work.holding, 0u);
        EXPECT_LE(work.most_holding, kLayersAhead) << threads << " threads";
        EXPECT_GE(work.most_holding, 2u);
    }
}

TEST(Schedule, NoLayersIsNoWork) {
    Recorder work({});
    run_layers(work.begins, 0, work);
    EXPECT_EQ(work.most_holding, 0u);
}

class Failing final : public LayerWork {
public:
    void evaluate(std::size_t) override {}
    void mesh(std::size_t brick) override {
        if (brick == 5) throw std::length_error("too many triangles");
    }
    void release(std::size_t, std::size_t) override {}
};

TEST(Schedule, AnExceptionInTheWorkComesOut) {
    Failing work;
    const std::vector<std::size_t> begins{0, 4, 8, 12};
    EXPECT_THROW(run_layers(begins, 16, work), std::length_error);
}

}  // namespace
}  // namespace imp
