#include "kernels/Kernel.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace spherule {

namespace {

constexpr double pi = std::numbers::pi;

double pow4(double x) { return (x * x) * (x * x); }
double pow5(double x) { return pow4(x) * x; }

// Shape functions f(q) and f'(q) of SPEC.md section 1 (the normalisation is applied by Kernel).
double shape(KernelType type, double q) {
    switch (type) {
        case KernelType::quintic: {
            double f = 0;
            if (q < 3) f += pow5(3 - q);
            if (q < 2) f -= 6 * pow5(2 - q);
            if (q < 1) f += 15 * pow5(1 - q);
            return f;
        }
        case KernelType::wendlandC2: {
            if (q >= 2) return 0;
            const double t = 1 - 0.5 * q;
            return pow4(t) * (2 * q + 1);
        }
        case KernelType::wendlandC4: {
            if (q >= 2) return 0;
            const double t = 1 - 0.5 * q;
            const double t3 = t * t * t;
            return t3 * t3 * (35.0 / 12.0 * q * q + 3 * q + 1);
        }
        case KernelType::cubic: {
            if (q < 1) return 1 - 1.5 * q * q * (1 - 0.5 * q);
            if (q < 2) {
                const double t = 2 - q;
                return 0.25 * t * t * t;
            }
            return 0;
        }
    }
    return 0;
}

double shapeDerivative(KernelType type, double q) {
    switch (type) {
        case KernelType::quintic: {
            double d = 0;
            if (q < 3) d -= 5 * pow4(3 - q);
            if (q < 2) d += 30 * pow4(2 - q);
            if (q < 1) d -= 75 * pow4(1 - q);
            return d;
        }
        case KernelType::wendlandC2: {
            // d/dq [(1-q/2)^4 (2q+1)] = -5 q (1-q/2)^3
            if (q >= 2) return 0;
            const double t = 1 - 0.5 * q;
            return -5 * q * t * t * t;
        }
        case KernelType::wendlandC4: {
            // d/dq [(1-q/2)^6 (35q^2/12 + 3q + 1)] = -(14/3) q (1 + 5q/2) (1-q/2)^5
            if (q >= 2) return 0;
            const double t = 1 - 0.5 * q;
            return -14.0 / 3.0 * q * (1 + 2.5 * q) * pow5(t);
        }
        case KernelType::cubic: {
            if (q < 1) return -3 * q + 2.25 * q * q;
            if (q < 2) {
                const double t = 2 - q;
                return -0.75 * t * t;
            }
            return 0;
        }
    }
    return 0;
}

// sigma_d of SPEC.md section 1.
double sigma(KernelType type, int dim) {
    const bool two = dim == 2;
    switch (type) {
        case KernelType::quintic: return two ? 7.0 / (478.0 * pi) : 1.0 / (120.0 * pi);
        case KernelType::wendlandC2: return two ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi);
        case KernelType::wendlandC4: return two ? 9.0 / (4.0 * pi) : 495.0 / (256.0 * pi);
        case KernelType::cubic: return two ? 10.0 / (7.0 * pi) : 1.0 / pi;
    }
    return 0;
}

}  // namespace

KernelType kernelTypeFromName(const std::string& name) {
    if (name == "quintic") return KernelType::quintic;
    if (name == "wendlandC2") return KernelType::wendlandC2;
    if (name == "wendlandC4") return KernelType::wendlandC4;
    if (name == "cubic") return KernelType::cubic;
    throw std::invalid_argument("unknown kernel '" + name + "' (expected quintic, wendlandC2, wendlandC4 or cubic)");
}

std::string kernelName(KernelType type) {
    switch (type) {
        case KernelType::quintic: return "quintic";
        case KernelType::wendlandC2: return "wendlandC2";
        case KernelType::wendlandC4: return "wendlandC4";
        case KernelType::cubic: return "cubic";
    }
    return "unknown";
}

std::vector<std::string> kernelNames() { return {"quintic", "wendlandC2", "wendlandC4", "cubic"}; }

template <int Dim>
Kernel<Dim>::Kernel(KernelType type, double h)
    : type_(type), h_(h), supportFactor_(type == KernelType::quintic ? 3.0 : 2.0), norm_(0) {
    if (!(h > 0) || !std::isfinite(h)) throw std::invalid_argument("kernel smoothing length h must be positive");
    norm_ = sigma(type, Dim) / std::pow(h, Dim);
}

template <int Dim>
double Kernel<Dim>::W(double r) const {
    if (r >= supportFactor_ * h_) return 0;  // r/h may round below the support factor
    return norm_ * shape(type_, r / h_);
}

template <int Dim>
double Kernel<Dim>::dWdr(double r) const {
    if (r >= supportFactor_ * h_) return 0;
    return norm_ / h_ * shapeDerivative(type_, r / h_);
}

template <int Dim>
void Kernel<Dim>::evaluate(double r, double& w, double& dwdr) const {
    if (r >= supportFactor_ * h_) {
        w = 0;
        dwdr = 0;
        return;
    }
    const double q = r / h_;
    w = norm_ * shape(type_, q);
    dwdr = norm_ / h_ * shapeDerivative(type_, q);
}

template class Kernel<2>;
template class Kernel<3>;

}  // namespace spherule
