#include "render/link_fields.hpp"

#include "render/assets.hpp"

#include <algorithm>
#include <cmath>

namespace rfem::render {

std::string parseLinkField(const std::string& text, LinkField& out) {
    if (text == "none") out = LinkField::None;
    else if (text == "bending") out = LinkField::BendingMoment;
    else if (text == "twist") out = LinkField::Twist;
    else if (text == "axial") out = LinkField::AxialForce;
    else if (text == "energy") out = LinkField::StrainEnergy;
    else return "field '" + text + "': use none, bending, twist, axial or energy";
    return "";
}

const char* linkFieldName(LinkField field) {
    switch (field) {
        case LinkField::None: return "none";
        case LinkField::BendingMoment: return "bending moment";
        case LinkField::Twist: return "twisting moment";
        case LinkField::AxialForce: return "axial force";
        case LinkField::StrainEnergy: return "SDE strain energy";
    }
    return "?";
}

const char* linkFieldUnit(LinkField field) {
    switch (field) {
        case LinkField::None: return "";
        case LinkField::BendingMoment:
        case LinkField::Twist: return "N m";
        case LinkField::AxialForce: return "N";
        case LinkField::StrainEnergy: return "J";
    }
    return "";
}

std::vector<double> sdeFieldValues(const Model& model, const double* q, LinkField field) {
    const LinkDivision& division = model.division();
    std::vector<double> values(static_cast<size_t>(division.n), 0.0);
    if (!q || field == LinkField::None) return values;
    for (int i = 1; i <= division.n; ++i) {
        const SpringDampingElement& s = division.springs[static_cast<size_t>(i - 1)];
        const SdeDeformation d = sdeDeformation(s, i == 1 ? nullptr : q + 6 * (i - 2), q + 6 * (i - 1));
        double v = 0.0;
        switch (field) {
            case LinkField::None: break;
            case LinkField::BendingMoment: v = std::hypot(s.k[0] * d.dphi[0], s.k[1] * d.dphi[1]); break;
            case LinkField::Twist: v = s.k[2] * d.dphi[2]; break;
            case LinkField::AxialForce: v = s.c[2] * d.dx[2]; break;
            case LinkField::StrainEnergy:
                for (int k = 0; k < 3; ++k) v += 0.5 * (s.c[k] * d.dx[k] * d.dx[k] + s.k[k] * d.dphi[k] * d.dphi[k]);
                break;
        }
        values[static_cast<size_t>(i - 1)] = v;
    }
    return values;
}

void fieldColor(double value, double lo, double hi, float rgb[3]) {
    const double s = hi > lo ? (value - lo) / (hi - lo) : 0.5;
    activeColorMap().colorAt(s, rgb);
}

}  // namespace rfem::render
