#pragma once
// Dunavant's 7-point rule on a triangle, exact to degree 5: node (u, v) stands for the
// barycentric point (1 − u − v, u, v); the weights sum to 1 (times the triangle's area).

namespace manifold_uv {

struct TriangleRuleNode {
  double u, v, w;
};

constexpr TriangleRuleNode kTriangleRule7[7] = {
    {1.0 / 3, 1.0 / 3, 0.225},
    {0.470142064105115, 0.470142064105115, 0.132394152788506},
    {0.059715871789770, 0.470142064105115, 0.132394152788506},
    {0.470142064105115, 0.059715871789770, 0.132394152788506},
    {0.101286507323456, 0.101286507323456, 0.125939180544827},
    {0.797426985353087, 0.101286507323456, 0.125939180544827},
    {0.101286507323456, 0.797426985353087, 0.125939180544827}};

}  // namespace manifold_uv
