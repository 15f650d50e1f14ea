// MeshSurface's sampling is uniform by area, as its header says: a triangle three times larger gets three times the
// samples, and within a triangle its central quarter (the midpoints' triangle) gets a quarter. Each bound is four
// standard deviations of the binomial count, so the test fails on a biased sampler, not on chance.
#include <grasp/geometry/mesh_surface.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using grasp::geometry::MeshSurface;

// Two separate right triangles in z = 0, legs 1 and sqrt(3): areas 0.5 and 1.5. Counter-clockwise seen from +z.
const std::vector<float> vertices{0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 5 + 1.7320508f, 0, 0, 5, 1.7320508f, 0};
const std::vector<uint32_t> triangles{0, 1, 2, 3, 4, 5};

// Within four standard deviations of a binomial(n, p) count.
void expect_share(int count, int n, double p, const char* what) {
    const double sigma = std::sqrt(n * p * (1 - p));
    EXPECT_NEAR(count, n * p, 4 * sigma) << what << ": " << count << " of " << n;
}

TEST(MeshSurface, SamplesAreUniformByAreaAcrossAndWithinTriangles) {
    const MeshSurface surface(vertices, triangles);
    EXPECT_NEAR(surface.area(), 2.0, 1e-6);
    std::mt19937_64 random(5);
    const int n = 40000;
    int on_large = 0, in_central_quarter = 0, on_small = 0;
    for (int i = 0; i < n; ++i) {
        const auto sample = surface.sample(random);
        EXPECT_NEAR(sample.point.z(), 0.0, 1e-9);
        EXPECT_TRUE(sample.normal.isApprox(Eigen::Vector3d::UnitZ(), 1e-9)) << "outward by the winding";
        if (sample.point.x() >= 4.5) {
            ++on_large;
            continue;
        }
        ++on_small;
        // The midpoints' triangle of (0,0), (1,0), (0,1): x + y >= 1/2, x <= 1/2, y <= 1/2.
        const double x = sample.point.x(), y = sample.point.y();
        ASSERT_GE(x, -1e-9);
        ASSERT_GE(y, -1e-9);
        ASSERT_LE(x + y, 1 + 1e-9);
        in_central_quarter += x + y >= 0.5 && x <= 0.5 && y <= 0.5;
    }
    expect_share(on_large, n, 0.75, "the larger triangle");
    expect_share(in_central_quarter, on_small, 0.25, "the central quarter of the smaller one");
}

TEST(MeshSurface, AMeshWithoutAreaIsRefused) {
    EXPECT_THROW(MeshSurface({0, 0, 0, 1, 0, 0, 2, 0, 0}, {0, 1, 2}), std::invalid_argument) << "a flat triangle";
    EXPECT_THROW(MeshSurface({}, {}), std::invalid_argument);
}

}  // namespace
