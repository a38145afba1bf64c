#pragma once
// SPH kernels of SPEC.md section 1: W = sigma_d / h^d * f(q), q = r/h.
#include <string>
#include <vector>

namespace spherule {

enum class KernelType { quintic, wendlandC2, wendlandC4, cubic };

KernelType kernelTypeFromName(const std::string& name);  // throws std::invalid_argument
std::string kernelName(KernelType type);
std::vector<std::string> kernelNames();

template <int Dim>
class Kernel {
public:
    Kernel(KernelType type, double h);

    KernelType type() const { return type_; }
    double h() const { return h_; }
    double supportFactor() const { return supportFactor_; }  // 3 quintic, 2 the others
    double support() const { return supportFactor_ * h_; }   // radius of support
    double W(double r) const;
    double dWdr(double r) const;  // <= 0 for r > 0
    // W(r) and dW/dr(r) in one call, for the neighbour-list hot loop.
    void evaluate(double r, double& w, double& dwdr) const;
    double W0() const { return W(0.0); }

private:
    KernelType type_;
    double h_;
    double supportFactor_;
    double norm_;  // sigma_d / h^d
};

extern template class Kernel<2>;
extern template class Kernel<3>;

}  // namespace spherule
