// Small fixed-size vector for particle positions, velocities and accelerations.
#pragma once

#include <array>
#include <cmath>

namespace disph {

template <int Dim>
struct Vec {
    std::array<double, Dim> c{};

    constexpr double& operator[](int k) { return c[k]; }
    constexpr double operator[](int k) const { return c[k]; }

    constexpr Vec& operator+=(const Vec& o) {
        for (int k = 0; k < Dim; ++k) c[k] += o.c[k];
        return *this;
    }
    constexpr Vec& operator-=(const Vec& o) {
        for (int k = 0; k < Dim; ++k) c[k] -= o.c[k];
        return *this;
    }
    constexpr Vec& operator*=(double s) {
        for (int k = 0; k < Dim; ++k) c[k] *= s;
        return *this;
    }
    friend constexpr Vec operator+(Vec a, const Vec& b) { return a += b; }
    friend constexpr Vec operator-(Vec a, const Vec& b) { return a -= b; }
    friend constexpr Vec operator*(Vec a, double s) { return a *= s; }
    friend constexpr Vec operator*(double s, Vec a) { return a *= s; }
    friend constexpr Vec operator-(Vec a) { return a *= -1.0; }
    friend constexpr bool operator==(const Vec&, const Vec&) = default;
};

// The first Dim components of a spec's 3-component point.
template <int Dim>
constexpr Vec<Dim> vec(const std::array<double, 3>& a) {
    Vec<Dim> v;
    for (int k = 0; k < Dim; ++k) v[k] = a[static_cast<std::size_t>(k)];
    return v;
}

template <int Dim>
constexpr double dot(const Vec<Dim>& a, const Vec<Dim>& b) {
    double s = 0.0;
    for (int k = 0; k < Dim; ++k) s += a[k] * b[k];
    return s;
}

template <int Dim>
constexpr double norm2(const Vec<Dim>& a) { return dot(a, a); }

template <int Dim>
inline double norm(const Vec<Dim>& a) { return std::sqrt(norm2(a)); }

}  // namespace disph
