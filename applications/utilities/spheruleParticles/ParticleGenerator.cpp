#include "ParticleGenerator.hpp"

#include <muParser.h>

#include <cmath>
#include <memory>
#include <random>

namespace spherule {

ParticleDictSettings readParticleDictSettings(const Dictionary& dict)
{
    dict.checkKeywords({"spacing", "lattice", "jitter", "jitterSeed", "regions", "relax"});
    ParticleDictSettings s;
    s.spacing = dict.getScalar("spacing", dim::length);
    if (!(s.spacing > 0)) throw dict.error("spacing", "must be positive");
    s.lattice = dict.getChoiceOr("lattice", {"cubic", "square", "hexagonal"}, "cubic");
    if (s.lattice == "hexagonal")
        throw dict.error("lattice", "the hexagonal lattice is not available yet (use cubic)");
    s.jitter = dict.getScalarOr("jitter", 0.0, dim::none);
    if (!(s.jitter >= 0 && s.jitter < 0.5)) throw dict.error("jitter", "must lie in [0, 0.5) (a fraction of spacing)");
    s.jitterSeed = dict.getIntOr("jitterSeed", 1);
    if (dict.found("relax")) throw dict.error("relax", "particle relaxation is not available yet");
    return s;
}

namespace {

// A compiled initial-field expression in x y z (or a constant).
class FieldExpression {
public:
    FieldExpression(const Dictionary& dict, const std::string& key, const std::string& text)
    {
        parser_.DefineVar("x", &x_);
        parser_.DefineVar("y", &y_);
        parser_.DefineVar("z", &z_);
        parser_.DefineConst("pi", M_PI);
        try {
            parser_.SetExpr(text);
            parser_.Eval();  // compile now: report syntax errors before any particle is made
        } catch (const mu::Parser::exception_type& e) {
            throw dict.error(key, "invalid expression \"" + text + "\": " + e.GetMsg());
        }
        key_ = key;
        dict_ = &dict;
    }
    double operator()(double x, double y, double z)
    {
        x_ = x;
        y_ = y;
        z_ = z;
        double v;
        try {
            v = parser_.Eval();
        } catch (const mu::Parser::exception_type& e) {
            throw dict_->error(key_, "cannot evaluate: " + e.GetMsg());
        }
        if (!std::isfinite(v))
            throw dict_->error(key_, "evaluates to a non-finite value at (" + std::to_string(x) + " " +
                                         std::to_string(y) + " " + std::to_string(z) + ")");
        return v;
    }

private:
    mu::Parser parser_;
    double x_ = 0, y_ = 0, z_ = 0;
    std::string key_;
    const Dictionary* dict_ = nullptr;
};

struct Region {
    std::string name;
    const Dictionary* dict = nullptr;
    enum class Shape { box, sphere, cylinder } shape = Shape::box;
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  // box min/max; cylinder p1/p2; sphere centre
    double radius = 0;
    int phase = 0;
    std::unique_ptr<FieldExpression> T, p;
    std::vector<std::unique_ptr<FieldExpression>> U;
    std::size_t count = 0;

    Eigen::Vector3d lo, hi;  // bounding box

    bool contains(const Eigen::Vector3d& x, int dim) const
    {
        switch (shape) {
        case Shape::box:
            for (int d = 0; d < dim; ++d)
                if (x[d] < a[d] || x[d] > b[d]) return false;
            return true;
        case Shape::sphere:
            return (x - a).head(dim).squaredNorm() <= radius * radius;
        case Shape::cylinder: {
            const Eigen::Vector3d axis = (b - a);
            const Eigen::Vector3d rel = x - a;
            Eigen::Vector3d axisD = axis, relD = rel;
            if (dim == 2) axisD[2] = relD[2] = 0;
            const double t = relD.dot(axisD) / axisD.squaredNorm();
            if (t < 0 || t > 1) return false;
            return (relD - t * axisD).squaredNorm() <= radius * radius;
        }
        }
        return false;
    }
};


Eigen::Vector3d toEigen(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

}  // namespace

template <int Dim>
void generateParticles(Simulation<Dim>& sim, const Dictionary& dict, const PhaseDensities& rho,
                       const DomainSettings& domain)
{
    const ParticleDictSettings settings = readParticleDictSettings(dict);
    const double dx = settings.spacing;
    const bool heat = sim.physics.heatTransfer.on;
    const bool flow = sim.physics.flow.on;

    if (!dict.found("regions")) throw dict.error("regions", "missing required sub-dictionary");
    const Dictionary& regionsDict = dict.subDict("regions");
    std::vector<Region> regions;
    for (const std::string& name : regionsDict.keys()) {
        if (!regionsDict.isDict(name)) throw regionsDict.error(name, "expected a region sub-dictionary");
        const Dictionary& r = regionsDict.subDict(name);
        Region region;
        region.name = name;
        region.dict = &r;
        const std::string type = r.getChoice("type", {"box", "sphere", "cylinder"});
        std::vector<std::string> allowed{"type", "phase", "T", "U", "p"};
        if (type == "box") {
            allowed.insert(allowed.end(), {"min", "max"});
            r.checkKeywords(allowed);
            region.shape = Region::Shape::box;
            region.a = toEigen(r.getVector("min", dim::length));
            region.b = toEigen(r.getVector("max", dim::length));
            for (int d = 0; d < Dim; ++d)
                if (!(region.b[d] > region.a[d])) throw r.error("max", "the box is empty (max <= min on an axis)");
            region.lo = region.a;
            region.hi = region.b;
        } else if (type == "sphere") {
            allowed.insert(allowed.end(), {"centre", "radius"});
            r.checkKeywords(allowed);
            region.shape = Region::Shape::sphere;
            region.a = toEigen(r.getVector("centre", dim::length));
            region.radius = r.getScalar("radius", dim::length);
            if (!(region.radius > 0)) throw r.error("radius", "must be positive");
            region.lo = region.a.array() - region.radius;
            region.hi = region.a.array() + region.radius;
        } else {
            allowed.insert(allowed.end(), {"p1", "p2", "radius"});
            r.checkKeywords(allowed);
            region.shape = Region::Shape::cylinder;
            region.a = toEigen(r.getVector("p1", dim::length));
            region.b = toEigen(r.getVector("p2", dim::length));
            region.radius = r.getScalar("radius", dim::length);
            if (!(region.radius > 0)) throw r.error("radius", "must be positive");
            Eigen::Vector3d axis = region.b - region.a;
            if (Dim == 2) axis[2] = 0;
            if (axis.norm() == 0) throw r.error("p2", "p1 and p2 coincide");
            region.lo = region.a.cwiseMin(region.b).array() - region.radius;
            region.hi = region.a.cwiseMax(region.b).array() + region.radius;
        }
        const std::string phase = r.getChoiceOr("phase", {"solid", "liquid"}, "solid");
        region.phase = phase == "liquid" ? 1 : 0;
        if (heat) {
            if (!r.found("T")) throw r.error("T", "missing initial temperature (heatTransfer is on)");
            region.T = std::make_unique<FieldExpression>(r, "T", r.getExpression("T"));
        }
        if (flow) {
            if (r.found("U")) {
                const auto u = r.getExpressionList("U");
                if (u.size() != 3 && u.size() != static_cast<std::size_t>(Dim))
                    throw r.error("U", "expected a vector of 3 components");
                for (int d = 0; d < Dim; ++d) region.U.push_back(std::make_unique<FieldExpression>(r, "U", u[d]));
            }
            if (r.found("p")) region.p = std::make_unique<FieldExpression>(r, "p", r.getExpression("p"));
        }
        if (domain.min && domain.max)
            for (int d = 0; d < Dim; ++d)
                if (region.hi[d] <= (*domain.min)[d] || region.lo[d] >= (*domain.max)[d])
                    throw r.error("type", "the region lies outside the domain of constant/domain");
        regions.push_back(std::move(region));
    }
    if (regions.empty()) throw dict.error("regions", "no region given");

    // The lattice of cell centres: anchored at the domain's min, or at the regions' lower corner.
    Eigen::Vector3d lo = regions[0].lo, hi = regions[0].hi;
    for (const Region& r : regions) {
        lo = lo.cwiseMin(r.lo);
        hi = hi.cwiseMax(r.hi);
    }
    Eigen::Vector3d origin = lo;
    if (domain.min) {
        origin = toEigen(*domain.min);
        for (int d = 0; d < Dim; ++d) lo[d] = std::max(lo[d], origin[d]);
        if (domain.max)
            for (int d = 0; d < Dim; ++d) hi[d] = std::min(hi[d], (*domain.max)[d]);
    }
    std::array<long long, 3> first{0, 0, 0}, last{0, 0, 0};
    double cells = 1;
    for (int d = 0; d < Dim; ++d) {
        first[d] = static_cast<long long>(std::floor((lo[d] - origin[d]) / dx - 0.5));
        last[d] = static_cast<long long>(std::ceil((hi[d] - origin[d]) / dx - 0.5));
        cells *= static_cast<double>(last[d] - first[d] + 1);
    }
    if (cells > 2e9) throw dict.error("spacing", "the regions would need more than 2e9 lattice cells");

    std::mt19937_64 random(static_cast<std::uint64_t>(settings.jitterSeed));
    std::uniform_real_distribution<double> uniform(-settings.jitter * dx, settings.jitter * dx);

    auto& P = sim.particles;
    P.resize(0);
    std::vector<Vec<Dim>> x;
    std::vector<int> owner;
    std::array<long long, 3> i{first[0], first[1], first[2]};
    const int dims = Dim;
    for (i[2] = first[2]; i[2] <= (Dim == 3 ? last[2] : first[2]); ++i[2])
        for (i[1] = first[1]; i[1] <= last[1]; ++i[1])
            for (i[0] = first[0]; i[0] <= last[0]; ++i[0]) {
                Eigen::Vector3d c = Eigen::Vector3d::Zero();
                for (int d = 0; d < Dim; ++d) c[d] = origin[d] + (static_cast<double>(i[d]) + 0.5) * dx;
                int which = -1;
                for (std::size_t r = 0; r < regions.size(); ++r)
                    if (regions[r].contains(c, dims)) which = static_cast<int>(r);
                if (which < 0) continue;
                Vec<Dim> pos = c.head<Dim>();
                if (settings.jitter > 0)
                    for (int d = 0; d < Dim; ++d) pos[d] += uniform(random);
                x.push_back(pos);
                owner.push_back(which);
                ++regions[which].count;
            }
    for (const Region& r : regions)
        if (r.count == 0)
            throw regionsDict.error(r.name, "the region holds no particles (is it smaller than the spacing, or "
                                            "hidden by later regions?)");

    const std::size_t n = x.size();
    P.resize(n);
    P.positions() = x;
    const double volume = std::pow(dx, Dim);
    const double h = sim.kernel.h();
    auto& m = P[sim.fields.mass];
    auto& density = P[sim.fields.density];
    auto& hField = P[sim.fields.smoothingLength];
    auto& phase = P[sim.fields.phase];
    std::optional<ScalarField> T = heat ? P.findScalar("T") : std::nullopt;
    std::optional<VectorField> U = flow ? P.findVector("U") : std::nullopt;
    std::optional<ScalarField> p = flow ? P.findScalar("p") : std::nullopt;
    for (std::size_t a = 0; a < n; ++a) {
        Region& r = regions[owner[a]];
        P.ids()[a] = static_cast<Index>(a);
        phase[a] = r.phase;
        density[a] = r.phase == 1 ? rho.liquid : rho.solid;
        m[a] = density[a] * volume;
        hField[a] = h;
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        c.head<Dim>() = x[a];
        if (T) P[*T][a] = (*r.T)(c[0], c[1], c[2]);
        if (U && !r.U.empty())
            for (int d = 0; d < Dim; ++d) P[*U][a][d] = (*r.U[d])(c[0], c[1], c[2]);
        if (p && r.p) P[*p][a] = (*r.p)(c[0], c[1], c[2]);
    }
}

template void generateParticles(Simulation<2>&, const Dictionary&, const PhaseDensities&, const DomainSettings&);
template void generateParticles(Simulation<3>&, const Dictionary&, const PhaseDensities&, const DomainSettings&);

}  // namespace spherule
