// DISTANCE_FILTER (thesis §4.1.4.2, docs/domain.md §6): greedy in dataset order, a candidate is dropped when some
// candidate kept before it, in the same parent frame, is closer than abs_euclidean_distance_threshold and each of
// |Δroll|, |Δpitch|, |Δyaw| (ZYX, wrapped to (-180, 180]) is under its threshold. Kept candidates keep their order.
//
// Kept candidates go into a grid of cells one distance threshold wide and, when the yaw threshold allows three
// or more, yaw buckets at least one yaw threshold wide (wrapping at ±180°). A candidate is compared only with those
// in the 27 x 3 cells around it: every candidate close enough in position and yaw is in one of them, which makes the
// result identical to comparing with every kept candidate, in O(N) expected time even for dense datasets.
#include <grasp/geometry/pose.hpp>
#include <grasp/sdk/plugin.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <unordered_map>

namespace {

struct Thresholds {
    double distance;
    double roll, pitch, yaw;  // degrees
};

struct Item {
    Eigen::Vector3d position;
    double roll, pitch, yaw;  // degrees
};

Item item_of(const grasp_candidate& candidate) {
    const grasp::geometry::Pose pose = grasp::geometry::from_abi(candidate.pose);
    const grasp::geometry::ZyxAngles angles = grasp::geometry::to_zyx(pose.orientation);
    return {pose.position, grasp::geometry::radians_to_degrees(angles.roll),
            grasp::geometry::radians_to_degrees(angles.pitch), grasp::geometry::radians_to_degrees(angles.yaw)};
}

bool duplicates(const Item& a, const Item& b, const Thresholds& t) {
    return (a.position - b.position).norm() < t.distance &&
           std::abs(grasp::geometry::wrap_degrees(a.roll - b.roll)) < t.roll &&
           std::abs(grasp::geometry::wrap_degrees(a.pitch - b.pitch)) < t.pitch &&
           std::abs(grasp::geometry::wrap_degrees(a.yaw - b.yaw)) < t.yaw;
}

struct Cell {
    int64_t x, y, z;
    uint32_t frame;
    uint32_t yaw;
    bool operator==(const Cell& other) const {
        return x == other.x && y == other.y && z == other.z && frame == other.frame && yaw == other.yaw;
    }
};

constexpr uint32_t none = std::numeric_limits<uint32_t>::max();

struct CellHash {
    std::size_t operator()(const Cell& c) const {
        uint64_t h = static_cast<uint64_t>(c.x) * 0x9E3779B97F4A7C15ull;
        h ^= static_cast<uint64_t>(c.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
        h ^= static_cast<uint64_t>(c.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
        h ^= (static_cast<uint64_t>(c.frame) << 32 | c.yaw) + (h << 6) + (h >> 2);
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

// The first kept candidate of each cell (the rest are linked through next_in_cell). Two layouts: a dense array over
// the cells' bounding box when it is small enough (every part-sized dataset: the 81 neighbour lookups are then
// mostly in cache), a hash map otherwise (outliers far away, tiny thresholds).
class DenseGrid {
public:
    static constexpr std::size_t max_cells_per_candidate = 8;

    // Empty (`usable` false) when the box has too many cells for `count` candidates.
    DenseGrid(const Cell& low, const Cell& high, uint32_t frames, uint32_t yaw_buckets, std::size_t count) : low_(low) {
        // One cell of margin on each side, so neighbours never leave the array.
        const double nx = static_cast<double>(high.x - low.x) + 3, ny = static_cast<double>(high.y - low.y) + 3,
                     nz = static_cast<double>(high.z - low.z) + 3;
        const double cells = nx * ny * nz * yaw_buckets * frames;
        if (cells > static_cast<double>(max_cells_per_candidate * count + 65536)) return;
        nx_ = static_cast<std::size_t>(nx);
        ny_ = static_cast<std::size_t>(ny);
        nz_ = static_cast<std::size_t>(nz);
        yaw_buckets_ = yaw_buckets;
        heads_.assign(static_cast<std::size_t>(cells), none);
    }
    bool usable() const { return !heads_.empty(); }
    uint32_t first(const Cell& c) const { return heads_[index(c)]; }
    uint32_t& slot(const Cell& c) { return heads_[index(c)]; }

private:
    std::size_t index(const Cell& c) const {
        const auto x = static_cast<std::size_t>(c.x - low_.x + 1), y = static_cast<std::size_t>(c.y - low_.y + 1),
                   z = static_cast<std::size_t>(c.z - low_.z + 1);
        return (((static_cast<std::size_t>(c.frame) * yaw_buckets_ + c.yaw) * nz_ + z) * ny_ + y) * nx_ + x;
    }
    Cell low_;
    std::size_t nx_ = 0, ny_ = 0, nz_ = 0, yaw_buckets_ = 1;
    std::vector<uint32_t> heads_;
};

class HashGrid {
public:
    explicit HashGrid(std::size_t count) { heads_.reserve(count); }
    uint32_t first(const Cell& c) const {
        const auto found = heads_.find(c);
        return found == heads_.end() ? none : found->second;
    }
    uint32_t& slot(const Cell& c) { return heads_.try_emplace(c, none).first->second; }

private:
    std::unordered_map<Cell, uint32_t, CellHash> heads_;
};

class DistanceFilter final : public grasp::sdk::PostprocessingPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.postprocessing.distance-filter")
            .name("DISTANCE_FILTER")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description("Drops candidates that duplicate an earlier kept one in position and roll, pitch and yaw.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_DETERMINISTIC)
            .config_schema(R"schema({
  "type": "object",
  "properties": {
    "abs_euclidean_distance_threshold": {"type": "number", "minimum": 0, "default": 0.01,
                                         "description": "metres; closer candidates may be duplicates; 0 keeps all"},
    "abs_roll_distance_threshold": {"type": "number", "minimum": 0, "default": 20, "description": "degrees"},
    "abs_pitch_distance_threshold": {"type": "number", "minimum": 0, "default": 20, "description": "degrees"},
    "abs_yaw_distance_threshold": {"type": "number", "minimum": 0, "default": 20, "description": "degrees"}
  },
  "additionalProperties": false
})schema");

    DistanceFilter(const grasp::sdk::Host& host, const nlohmann::json& json) : host_(host) {
        const grasp::sdk::Config config(json);
        thresholds_ = {config.require<double>("abs_euclidean_distance_threshold"),
                       config.require<double>("abs_roll_distance_threshold"),
                       config.require<double>("abs_pitch_distance_threshold"),
                       config.require<double>("abs_yaw_distance_threshold")};
        for (double t : {thresholds_.distance, thresholds_.roll, thresholds_.pitch, thresholds_.yaw}) {
            if (!(t >= 0.0) || !std::isfinite(t)) {
                throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "thresholds must be finite and not negative");
            }
        }
        const double buckets = thresholds_.yaw > 0.0 ? std::floor(360.0 / thresholds_.yaw) : 3.0;
        yaw_buckets_ = buckets >= 3.0 ? static_cast<uint32_t>(std::min(buckets, 3600.0)) : 1;
    }

    void process(const grasp_dataset_view& input, const grasp::sdk::CandidateSink& output) override {
        const grasp::sdk::Candidates candidates(input.candidates);
        if (thresholds_.distance == 0.0) {  // "closer than 0" never holds: every candidate is kept
            for (std::size_t i = 0; i < candidates.size(); ++i) output.emit(candidates[i], static_cast<int64_t>(i));
            return;
        }
        std::vector<Item> items(candidates.size());
        std::vector<Cell> cells(candidates.size());
        std::map<std::string, uint32_t> frames;
        Cell low{std::numeric_limits<int64_t>::max(), std::numeric_limits<int64_t>::max(),
                 std::numeric_limits<int64_t>::max(), 0, 0};
        Cell high{std::numeric_limits<int64_t>::min(), std::numeric_limits<int64_t>::min(),
                  std::numeric_limits<int64_t>::min(), 0, 0};
        double farthest = 0.0;
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            items[i] = item_of(candidates[i]);
            farthest = std::max(farthest, items[i].position.cwiseAbs().maxCoeff());
        }
        if (!std::isfinite(farthest)) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_ARGUMENT, "a candidate position is not finite");
        }
        // The grid only narrows the search; the threshold decides. Cells are the threshold wide, or wider when a
        // tiny threshold would number them beyond 64 bits: neighbours within the threshold still share a cell or
        // touch one.
        const double cell_size = std::max(thresholds_.distance, farthest * 1e-15);
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            if (i % 4096 == 0) host_.throw_if_cancelled();
            const char* frame = candidates[i].parent_frame_id ? candidates[i].parent_frame_id : "";
            cells[i] =
                cell_of(items[i], frames.emplace(frame, static_cast<uint32_t>(frames.size())).first->second, cell_size);
            low = {std::min(low.x, cells[i].x), std::min(low.y, cells[i].y), std::min(low.z, cells[i].z), 0, 0};
            high = {std::max(high.x, cells[i].x), std::max(high.y, cells[i].y), std::max(high.z, cells[i].z), 0, 0};
        }
        if (candidates.size() == 0) return;
        DenseGrid dense(low, high, static_cast<uint32_t>(frames.size()), yaw_buckets_, candidates.size());
        if (dense.usable()) {
            filter(candidates, items, cells, dense, output);
        } else {
            HashGrid hashed(candidates.size());
            filter(candidates, items, cells, hashed, output);
        }
    }

private:
    template <class Grid>
    void filter(const grasp::sdk::Candidates& candidates, const std::vector<Item>& items,
                const std::vector<Cell>& cells, Grid& grid, const grasp::sdk::CandidateSink& output) const {
        std::vector<uint32_t> next_in_cell(candidates.size(), none);  // kept candidates, as linked lists per cell
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            if (i % 4096 == 0) host_.throw_if_cancelled();
            if (is_duplicate(items, i, cells[i], grid, next_in_cell)) continue;
            uint32_t& head = grid.slot(cells[i]);
            next_in_cell[i] = head;
            head = static_cast<uint32_t>(i);
            output.emit(candidates[i], static_cast<int64_t>(i));
        }
    }

    Cell cell_of(const Item& item, uint32_t frame, double cell_size) const {
        const Eigen::Vector3d& position = item.position;
        auto index = [&](double coordinate) { return static_cast<int64_t>(std::floor(coordinate / cell_size)); };
        return {index(position.x()), index(position.y()), index(position.z()), frame, yaw_bucket(item.yaw)};
    }

    uint32_t yaw_bucket(double yaw_degrees) const {
        const double width = 360.0 / yaw_buckets_;
        const auto bucket = static_cast<int64_t>(std::floor((yaw_degrees + 180.0) / width));
        return static_cast<uint32_t>(((bucket % yaw_buckets_) + yaw_buckets_) % yaw_buckets_);
    }

    template <class Grid>
    bool is_duplicate(const std::vector<Item>& items, std::size_t i, const Cell& home, const Grid& grid,
                      const std::vector<uint32_t>& next_in_cell) const {
        const uint32_t yaws[3] = {home.yaw, (home.yaw + 1) % yaw_buckets_,
                                  (home.yaw + yaw_buckets_ - 1) % yaw_buckets_};
        const int yaw_count = yaw_buckets_ == 1 ? 1 : 3;
        for (int y = 0; y < yaw_count; ++y) {
            for (int64_t dx = -1; dx <= 1; ++dx) {
                for (int64_t dy = -1; dy <= 1; ++dy) {
                    for (int64_t dz = -1; dz <= 1; ++dz) {
                        const uint32_t first = grid.first({home.x + dx, home.y + dy, home.z + dz, home.frame, yaws[y]});
                        for (uint32_t j = first; j != none; j = next_in_cell[j]) {
                            if (duplicates(items[i], items[j], thresholds_)) return true;
                        }
                    }
                }
            }
        }
        return false;
    }

    grasp::sdk::Host host_;
    Thresholds thresholds_{};
    uint32_t yaw_buckets_ = 1;  // 1: no yaw bucketing (a yaw threshold over 120°)
};

}  // namespace

GRASP_EXPORT_PLUGINS(DistanceFilter)
