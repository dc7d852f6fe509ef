// Test meshes: a UV sphere, an axis-aligned cube, a flat grid; shared by the mesh tests and the
// mesh benchmark.
#pragma once

#include <cmath>
#include <memory>

#include "core/model/mesh_desc.h"

namespace zs::test {

// Orients every triangle so that (b - a) x (c - a) points away from `inner` (convex meshes).
inline void OrientOutward(MeshData &m, const Point3 &inner) {
    for (auto &t : m.triangles) {
        const Point3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
        if (Dot(Cross(b - a, c - a), (a + b + c) * (1.0 / 3) - inner) < 0) std::swap(t[1], t[2]);
    }
}

// Sphere of radius r at the origin: nLat bands from pole (0,0,r) to pole (0,0,-r), nLon segments;
// 2 nLon (nLat - 1) triangles with shared vertices. Normals (the exact sphere's) if `normals`.
inline std::shared_ptr<MeshData> UvSphere(double r, int nLat, int nLon, bool normals = false) {
    auto m = std::make_shared<MeshData>();
    m->vertices.push_back({0, 0, r});
    for (int i = 1; i < nLat; ++i) {
        double th = M_PI * i / nLat;
        for (int j = 0; j < nLon; ++j) {
            double ph = 2 * M_PI * j / nLon;
            m->vertices.push_back({r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph),
                                   r * std::cos(th)});
        }
    }
    m->vertices.push_back({0, 0, -r});
    const int south = static_cast<int>(m->vertices.size()) - 1;
    auto ring = [nLon](int i, int j) { return 1 + (i - 1) * nLon + (j % nLon); };
    for (int j = 0; j < nLon; ++j) {
        m->triangles.push_back({0, ring(1, j), ring(1, j + 1)});
        m->triangles.push_back({south, ring(nLat - 1, j + 1), ring(nLat - 1, j)});
        for (int i = 1; i + 1 < nLat; ++i) {
            m->triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
            m->triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
        }
    }
    OrientOutward(*m, {0, 0, 0});
    if (normals)
        for (const Point3 &v : m->vertices) m->normals.push_back(v / r);
    return m;
}

// The cube [-1, 1]^3: 8 vertices, 12 triangles, outward.
inline std::shared_ptr<MeshData> UnitCube() {
    auto m = std::make_shared<MeshData>();
    for (int i = 0; i < 8; ++i)
        m->vertices.push_back({(i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0});
    // Faces as corner quads (a, b, c, d around the face), split along a-c.
    const int quads[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                             {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    for (const auto &q : quads) {
        m->triangles.push_back({q[0], q[1], q[2]});
        m->triangles.push_back({q[0], q[2], q[3]});
    }
    OrientOutward(*m, {0, 0, 0});
    return m;
}

// The square [-1, 1]^2 at z = 0 in n x n cells, two triangles per cell, diagonals alternating.
inline std::shared_ptr<MeshData> FlatGrid(int n) {
    auto m = std::make_shared<MeshData>();
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) m->vertices.push_back({-1 + 2.0 * j / n, -1 + 2.0 * i / n, 0});
    auto v = [n](int i, int j) { return i * (n + 1) + j; };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            if ((i + j) % 2 == 0) {
                m->triangles.push_back({v(i, j), v(i, j + 1), v(i + 1, j + 1)});
                m->triangles.push_back({v(i, j), v(i + 1, j + 1), v(i + 1, j)});
            } else {
                m->triangles.push_back({v(i, j), v(i, j + 1), v(i + 1, j)});
                m->triangles.push_back({v(i, j + 1), v(i + 1, j + 1), v(i + 1, j)});
            }
        }
    return m;
}

}  // namespace zs::test
