// The rows of the variant registry (model.hpp), apart from the model so that the scene library
// stands alone (solver/CMakeLists.txt).
#include "rfem/model.hpp"

namespace rfem {

const std::vector<VariantInfo>& variantRegistry() {
    static const std::vector<VariantInfo> rows = {
        {Variant::StaticLinear, "static-linear", "vibrations about a fixed base, K q only (B = C = F = Ω = 0)", false, true},
        {Variant::StaticNonlinear, "static-nonlinear", "vibrations about a fixed base with Ω(q) (B = C = F = 0)", false, true},
        {Variant::Linear, "linear", "moving base without Ω(q): no centrifugal stiffening", true, true},
        {Variant::Nonlinear, "nonlinear", "all terms of the paper's equations (38)", true, true},
        {Variant::Rigid, "rigid", "n = 0: the link moves rigidly with the base", true, true},
        {Variant::Exact, "exact", "finite rotations of the RFEs (beyond the paper)", true, false},
    };
    return rows;
}

std::string variantName(Variant v) {
    for (const VariantInfo& row : variantRegistry())
        if (row.variant == v) return row.name;
    return "?";
}

bool parseVariant(const std::string& name, Variant& out) {
    for (const VariantInfo& row : variantRegistry())
        if (name == row.name) {
            out = row.variant;
            return true;
        }
    return false;
}

std::vector<std::string> variantNames() {
    std::vector<std::string> names;
    for (const VariantInfo& row : variantRegistry()) names.emplace_back(row.name);
    return names;
}

std::string sdeRotationName(SdeRotation r) { return r == SdeRotation::EulerXyz ? "euler-xyz" : "rotation-vector"; }

bool parseSdeRotation(const std::string& name, SdeRotation& out) {
    for (SdeRotation r : {SdeRotation::RotationVector, SdeRotation::EulerXyz})
        if (name == sdeRotationName(r)) {
            out = r;
            return true;
        }
    return false;
}

std::vector<std::string> sdeRotationNames() { return {"rotation-vector", "euler-xyz"}; }

std::string coordinatesName(Coordinates c) { return c == Coordinates::Planar ? "planar" : "full"; }

bool parseCoordinates(const std::string& name, Coordinates& out) {
    for (Coordinates c : {Coordinates::Full, Coordinates::Planar})
        if (name == coordinatesName(c)) {
            out = c;
            return true;
        }
    return false;
}

std::vector<std::string> coordinatesNames() { return {"full", "planar"}; }

}  // namespace rfem
