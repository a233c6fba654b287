// Scene files: TOML → Scene, with every key validated (README.md, "Scene format").
#include <Eigen/Dense>
// toml++ (compiled in here, header-only) checks its parser's preconditions by assertions that
// release builds drop; the parser handles a failed one as the syntax error it is, but 3.3's
// fail on headers such as "[[[a]]]", so they are dropped in every build.
#define TOML_ASSERT(expr) static_cast<void>(0)
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "rfem/scene.hpp"
#include "rfem/validation.hpp"
#include "toml_shield.hpp"

namespace rfem {

SceneError::SceneError(std::string file, int line, int column, std::string key, const std::string& message)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) + ":" + std::to_string(column) : "") +
                         ": " + (key.empty() ? "" : key + ": ") + message),
      file_(std::move(file)), line_(line), column_(column), key_(std::move(key)) {}

namespace {

// The strings and keys of a tree parsed from shielded text, with their original characters.
void restoreShielded(toml::node& node, const TomlShield& shield) {
    if (toml::table* t = node.as_table()) {
        bool renamed = false;
        for (auto&& [k, v] : *t) {
            restoreShielded(v, shield);
            renamed = renamed || shield.restore(k.str()) != k.str();
        }
        if (!renamed) return;
        // keys are constant in a table: the entries move out under their restored keys and
        // back, so that the table keeps its own source position
        toml::table restored;
        for (auto&& [k, v] : *t) {
            const toml::key key(shield.restore(k.str()), toml::source_region(k.source()));
            v.visit([&](auto&& concrete) { restored.insert(key, std::move(concrete)); });
        }
        t->clear();
        for (auto&& entry : restored) {
            const toml::key& key = entry.first;  // a named variable: lambdas cannot capture bindings in C++17
            entry.second.visit([&](auto&& concrete) { t->insert(key, std::move(concrete)); });
        }
    } else if (toml::array* a = node.as_array()) {
        for (toml::node& e : *a) restoreShielded(e, shield);
    } else if (toml::value<std::string>* s = node.as_string()) {
        s->get() = shield.restore(s->get());
    }
}

// toml::parse of `text`, kept from the code points toml++ 3.3 mishandles (toml_shield.hpp).
// Throws toml::parse_error, its description with the original characters.
toml::table parseToml(const std::string& text, const std::string& sourceName) {
    const TomlShield shield(text);
    if (!shield.replacedAny()) return toml::parse(text, sourceName);
    toml::table root;
    try {
        root = toml::parse(shield.text(), sourceName);
    } catch (const toml::parse_error& e) {
        throw toml::parse_error(shield.restore(e.description()).c_str(), e.source());
    }
    restoreShielded(root, shield);
    return root;
}

size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

// A TOML number as a double. toml++'s value<double>() is empty for integers that a double
// cannot hold exactly (beyond 2^53), so integers are converted here.
double toDouble(const toml::node& n) {
    if (n.is_integer()) return static_cast<double>(n.value_exact<int64_t>().value());
    return n.value_exact<double>().value();
}

// A value as shown in a message: on one line, short, numbers in their shortest form.
std::string printed(const toml::node& node) {
    if (node.is_table()) return "a table";
    if (node.is_array_of_tables()) return "an array of tables";
    std::string s;
    if (node.is_floating_point()) {
        s = shortestDecimal(node.value_exact<double>().value());
    } else if (const toml::array* a = node.as_array()) {
        s = "[";
        for (size_t i = 0; i < a->size(); ++i) s += (i ? ", " : "") + printed(*a->get(i));
        s += "]";
    } else {
        std::ostringstream out;
        node.visit([&](auto&& v) { out << v; });
        s = out.str();
    }
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    if (s.size() > 60) s = s.substr(0, 57) + "...";
    return s;
}

// Splits "beam.segments[0].E" into ["beam", "segments", "[0]", "E"] (defined below).
std::string splitPath(const std::string& path, std::vector<std::string>& parts);

class Reader {
public:
    // `scene` is the scene being read: some ranges depend on what was read before (validation.hpp)
    Reader(std::string file, const std::set<std::string>& overridden, const Scene& scene)
        : file_(std::move(file)), overridden_(overridden), scene_(scene) {}

    ValueRange range(const std::string& key) const {
        return parameterRange(key, scene_.model, scene_.solver, scene_.time);
    }

    [[noreturn]] void fail(const toml::node* node, const std::string& key, const std::string& message) const {
        failAt(node, node, key, message);
    }

    // A required key is missing from table `parent`: the error points at the table.
    [[noreturn]] void failMissing(const toml::table& parent, const std::string& key, const std::string& message) const {
        failAt(nullptr, &parent, key, message);
    }

    // `value` is shown in the message (may be null); `location` gives line and column.
    [[noreturn]] void failAt(const toml::node* value, const toml::node* location, const std::string& key,
                             const std::string& message) const {
        int line = 0, column = 0;
        if (location && location->source().begin.line > 0) {
            line = static_cast<int>(location->source().begin.line);
            column = static_cast<int>(location->source().begin.column);
        }
        std::string where = file_;
        if (line == 0) {
            // Nodes made by --set have no source: name the override that made the key or a parent of it.
            for (const std::string& o : overridden_)
                if (key == o || key.rfind(o + ".", 0) == 0 || key.rfind(o + "[", 0) == 0) {
                    where += " (--set " + o + ")";
                    break;
                }
        }
        const std::string shown = value ? " = " + printed(*value) : "";
        throw SceneError(where, line, column, key, (shown.empty() ? "" : "value" + shown + ": ") + message);
    }

    // A problem found by validate(): at the node of its key, or of the nearest parent that the
    // file has (a key left at its default has no node of its own).
    [[noreturn]] void failProblem(const toml::table& root, const ValidationProblem& problem) const {
        std::vector<std::string> parts;
        splitPath(problem.key, parts);
        const toml::node* node = &root;
        const toml::node* value = nullptr;
        for (size_t i = 0; i < parts.size(); ++i) {
            const toml::node* next = nullptr;
            if (parts[i].front() == '[') {
                if (const toml::array* a = node->as_array()) next = a->get(std::stoul(parts[i].substr(1)));
            } else if (const toml::table* t = node->as_table()) {
                next = t->get(parts[i]);
            }
            if (!next) break;
            node = next;
            if (i + 1 == parts.size()) value = next;
        }
        failAt(value, node, problem.key, problem.message);
    }

    // Unknown keys are errors, with the nearest known key as a suggestion.
    void checkKeys(const toml::table& t, const std::string& path, std::initializer_list<const char*> known) const {
        for (auto&& [k, v] : t) {
            const std::string key(k.str());
            if (std::find_if(known.begin(), known.end(), [&](const char* s) { return key == s; }) != known.end()) continue;
            std::string best;
            size_t bestDistance = 4;
            for (const char* s : known) {
                const size_t d = editDistance(key, s);
                if (d < bestDistance) bestDistance = d, best = s;
            }
            std::string known_list;
            for (const char* s : known) known_list += (known_list.empty() ? "" : ", ") + std::string(s);
            fail(&v, join(path, key),
                 "unknown key" + (best.empty() ? "" : "; did you mean '" + best + "'?") + " (known: " + known_list + ")");
        }
    }

    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }

    const toml::table* table(const toml::table& t, const std::string& path, const char* key, bool required) const {
        const toml::node* n = t.get(key);
        if (!n) {
            if (required) failMissing(t, join(path, key), "missing required table");
            return nullptr;
        }
        if (!n->is_table()) fail(n, join(path, key), "must be a table");
        return n->as_table();
    }

    double number(const toml::table& t, const std::string& path, const char* key, const double* fallback) const {
        const toml::node* n = t.get(key);
        const std::string full = join(path, key);
        const ValueRange range = this->range(full);
        if (!n) {
            if (!fallback) failMissing(t, full, "missing required key; expected " + range.describe());
            return *fallback;
        }
        if (!n->is_number()) fail(n, full, "must be " + range.describe());
        const double v = toDouble(*n);
        if (!range.contains(v)) fail(n, full, "must be " + range.describe());
        return v;
    }
    double required(const toml::table& t, const std::string& path, const char* key) const {
        return number(t, path, key, nullptr);
    }
    double optional(const toml::table& t, const std::string& path, const char* key, double def) const {
        return number(t, path, key, &def);
    }

    long integer(const toml::table& t, const std::string& path, const char* key, const long* fallback) const {
        const toml::node* n = t.get(key);
        const std::string full = join(path, key);
        const ValueRange range = this->range(full);
        const std::string valid = range.describe();
        if (!n) {
            if (!fallback) failMissing(t, full, "missing required key; expected " + valid);
            return *fallback;
        }
        if (!n->is_integer()) fail(n, full, "must be " + valid);
        const long v = static_cast<long>(n->value<int64_t>().value());
        if (!range.contains(static_cast<double>(v))) fail(n, full, "must be " + valid);
        return v;
    }

    std::string choice(const toml::table& t, const std::string& path, const char* key,
                       const std::vector<std::string>& allowed, const std::string& def) const {
        const toml::node* n = t.get(key);
        const std::string full = join(path, key);
        std::string list;
        for (const auto& s : allowed) list += (list.empty() ? "\"" : ", \"") + s + "\"";
        if (!n) return def;
        if (!n->is_string()) fail(n, full, "must be one of " + list);
        const std::string v = n->value<std::string>().value();
        if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
            std::string best;
            size_t bestDistance = 4;
            for (const auto& s : allowed)
                if (editDistance(v, s) < bestDistance) bestDistance = editDistance(v, s), best = s;
            fail(n, full, "must be one of " + list + (best.empty() ? "" : "; did you mean \"" + best + "\"?"));
        }
        return v;
    }

    bool flag(const toml::table& t, const std::string& path, const char* key, bool def) const {
        const toml::node* n = t.get(key);
        if (!n) return def;
        if (!n->is_boolean()) fail(n, join(path, key), "must be true or false");
        return n->value<bool>().value();
    }

    std::string text(const toml::table& t, const std::string& path, const char* key, const std::string& def) const {
        const toml::node* n = t.get(key);
        if (!n) return def;
        if (!n->is_string()) fail(n, join(path, key), "must be a string");
        return n->value<std::string>().value();
    }

    std::vector<double> numbers(const toml::table& t, const std::string& path, const char* key, size_t count,
                                bool requiredKey) const {
        const toml::node* n = t.get(key);
        const std::string full = join(path, key);
        const std::string shape = count ? "an array of " + std::to_string(count) + " numbers" : "an array of numbers";
        if (!n) {
            if (requiredKey) failMissing(t, full, "missing required key; expected " + shape);
            return {};
        }
        if (!n->is_array()) fail(n, full, "must be " + shape);
        const toml::array& a = *n->as_array();
        if (count && a.size() != count) fail(n, full, "must be " + shape);
        std::vector<double> out;
        for (size_t i = 0; i < a.size(); ++i) {
            const toml::node& e = a[i];
            const std::string ek = full + "[" + std::to_string(i) + "]";
            const ValueRange range = this->range(ek);
            if (!e.is_number()) fail(&e, ek, "must be " + range.describe());
            const double v = toDouble(e);
            if (!range.contains(v)) fail(&e, ek, "must be " + range.describe());
            out.push_back(v);
        }
        return out;
    }

    const std::string& file() const { return file_; }

private:
    std::string file_;
    const std::set<std::string>& overridden_;
    const Scene& scene_;
};

// An array of tables, possibly empty (--set loads=[] removes the loads; toml++ does not count
// an empty array as an array of tables).
bool isListOfTables(const toml::node& n) {
    return n.is_array() && (n.as_array()->empty() || n.is_array_of_tables());
}

Segment readSegment(const Reader& r, const toml::table& t, const std::string& path) {
    r.checkKeys(t, path, {"length", "E", "G", "rho", "F", "J1", "J2", "kappa", "a1", "a2", "e", "retardation"});
    Segment s;
    s.length = r.required(t, path, "length");
    s.E = r.required(t, path, "E");
    s.G = r.required(t, path, "G");
    s.rho = r.required(t, path, "rho");
    s.F = r.required(t, path, "F");
    s.J1 = r.required(t, path, "J1");
    s.J2 = r.required(t, path, "J2");
    s.kappa = r.required(t, path, "kappa");
    s.a1 = r.optional(t, path, "a1", 1.0);
    s.a2 = r.optional(t, path, "a2", 1.0);
    s.e = r.optional(t, path, "e", 0.0);
    s.retardation = r.optional(t, path, "retardation", 0.0);
    return s;
}

JointProfile readProfile(const Reader& r, const toml::table& t, const std::string& path) {
    JointProfile p;
    const std::string kind = r.choice(t, path, "kind", {"constant", "cycloidal", "spin-up", "keyframes"}, "constant");
    if (kind == "constant") {
        r.checkKeys(t, path, {"kind", "value"});
        p.kind = JointProfile::Kind::Constant;
        p.initial = r.optional(t, path, "value", 0.0);
    } else if (kind == "cycloidal") {
        r.checkKeys(t, path, {"kind", "from", "to", "start", "duration"});
        p.kind = JointProfile::Kind::Cycloidal;
        p.initial = r.required(t, path, "from");
        p.final = r.required(t, path, "to");
        p.start = r.optional(t, path, "start", 0.0);
        p.duration = r.required(t, path, "duration");
    } else if (kind == "spin-up") {
        r.checkKeys(t, path, {"kind", "initial", "rate", "start", "duration"});
        p.kind = JointProfile::Kind::SpinUp;
        p.initial = r.optional(t, path, "initial", 0.0);
        p.rate = r.required(t, path, "rate");
        p.start = r.optional(t, path, "start", 0.0);
        p.duration = r.required(t, path, "duration");
    } else {
        r.checkKeys(t, path, {"kind", "times", "values", "velocities", "accelerations"});
        p.kind = JointProfile::Kind::Keyframes;
        p.times = r.numbers(t, path, "times", 0, true);
        p.values = r.numbers(t, path, "values", 0, true);
        p.velocities = r.numbers(t, path, "velocities", 0, false);
        p.accelerations = r.numbers(t, path, "accelerations", 0, false);
    }
    return p;
}

Eigen::Matrix4d readRigidTransform(const Reader& r, const toml::table& t, const std::string& path, const char* key) {
    const toml::node* n = t.get(key);
    const std::string full = Reader::join(path, key);
    if (!n) return Eigen::Matrix4d::Identity();
    const std::string shape = "a 4×4 rigid transform as 4 rows of 4 numbers, last row [0, 0, 0, 1]";
    if (!n->is_array() || n->as_array()->size() != 4) r.fail(n, full, "must be " + shape);
    Eigen::Matrix4d T;
    for (int i = 0; i < 4; ++i) {
        const toml::node& row = (*n->as_array())[static_cast<size_t>(i)];
        if (!row.is_array() || row.as_array()->size() != 4) r.fail(&row, full, "must be " + shape);
        for (int j = 0; j < 4; ++j) {
            const toml::node& e = (*row.as_array())[static_cast<size_t>(j)];
            if (!e.is_number() || !std::isfinite(toDouble(e))) r.fail(&e, full, "must be " + shape);
            T(i, j) = toDouble(e);
        }
    }
    return T;
}

BaseChain readBase(const Reader& r, const toml::table* t) {
    BaseChain chain;
    if (!t) return chain;
    const std::string path = "base";
    r.checkKeys(*t, path, {"joints", "to_r"});
    chain.lastToBase = readRigidTransform(r, *t, path, "to_r");
    if (const toml::node* joints = t->get("joints")) {
        if (!isListOfTables(*joints)) r.fail(joints, "base.joints", "must be an array of tables [[base.joints]]");
        const toml::array& a = *joints->as_array();
        for (size_t i = 0; i < a.size(); ++i) {
            const toml::table& jt = *a[i].as_table();
            const std::string jp = "base.joints[" + std::to_string(i) + "]";
            r.checkKeys(jt, jp, {"type", "a", "alpha", "d", "theta", "profile"});
            DhJoint j;
            j.type = r.choice(jt, jp, "type", {"rotary", "sliding"}, "rotary") == "rotary" ? DhJoint::Type::Rotary
                                                                                           : DhJoint::Type::Sliding;
            j.a = r.optional(jt, jp, "a", 0.0);
            j.alpha = r.optional(jt, jp, "alpha", 0.0);
            j.d = r.optional(jt, jp, "d", 0.0);
            j.theta = r.optional(jt, jp, "theta", 0.0);
            if (const toml::table* pt = r.table(jt, jp, "profile", false)) j.profile = readProfile(r, *pt, jp + ".profile");
            chain.joints.push_back(j);
        }
    }
    return chain;
}

// Reads `root` into `s`: the types and shapes of the keys here, every value against its range
// of validation.hpp as it is read (some ranges depend on keys read before), then the checks
// across keys by validate().
void readScene(const Reader& r, const toml::table& root, Scene& s) {
    r.checkKeys(root, "", {"title", "time", "beam", "model", "damping", "loads", "solver", "base"});
    s.title = r.text(root, "", "title", "");

    const toml::table& time = *r.table(root, "", "time", true);
    r.checkKeys(time, "time", {"end", "output_dt"});
    s.time.end = r.required(time, "time", "end");
    // the default interval obeys the range it is read with: never beyond the end
    s.time.outputInterval = r.optional(time, "time", "output_dt", std::min(0.01, s.time.end));

    const toml::table& beam = *r.table(root, "", "beam", true);
    r.checkKeys(beam, "beam", {"n", "segments"});
    s.model.n = static_cast<int>(r.integer(beam, "beam", "n", nullptr));
    const toml::node* segs = beam.get("segments");
    if (!segs) r.failMissing(beam, "beam.segments", "missing: at least one [[beam.segments]] table");
    if (!segs->is_array_of_tables() || segs->as_array()->empty())
        r.fail(segs, "beam.segments", "must be a non-empty array of tables [[beam.segments]]");
    const toml::array& sa = *segs->as_array();
    for (size_t i = 0; i < sa.size(); ++i)
        s.model.segments.push_back(readSegment(r, *sa[i].as_table(), "beam.segments[" + std::to_string(i) + "]"));

    if (const toml::table* model = r.table(root, "", "model", false)) {
        r.checkKeys(*model, "model", {"variant", "sde_rotation", "coordinates", "gravity"});
        const std::string v = r.choice(*model, "model", "variant", variantNames(), variantName(s.model.variant));
        parseVariant(v, s.model.variant);
        parseSdeRotation(r.choice(*model, "model", "sde_rotation", sdeRotationNames(), sdeRotationName(s.model.sdeRotation)),
                         s.model.sdeRotation);
        parseCoordinates(r.choice(*model, "model", "coordinates", coordinatesNames(), coordinatesName(s.model.coordinates)),
                         s.model.coordinates);
        const std::vector<double> g = r.numbers(*model, "model", "gravity", 3, false);
        if (!g.empty()) s.model.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
    }
    if (const toml::table* d = r.table(root, "", "damping", false)) {
        r.checkKeys(*d, "damping", {"alpha", "beta"});
        s.model.rayleigh.alpha = r.optional(*d, "damping", "alpha", 0.0);
        s.model.rayleigh.beta = r.optional(*d, "damping", "beta", 0.0);
    }
    if (const toml::node* loads = root.get("loads")) {
        if (!isListOfTables(*loads)) r.fail(loads, "loads", "must be an array of tables [[loads]]");
        const toml::array& la = *loads->as_array();
        for (size_t i = 0; i < la.size(); ++i) {
            const toml::table& lt = *la[i].as_table();
            const std::string lp = "loads[" + std::to_string(i) + "]";
            r.checkKeys(lt, lp, {"x3", "force", "moment"});
            PointLoad load;
            load.x3 = r.required(lt, lp, "x3");
            const auto f = r.numbers(lt, lp, "force", 3, false);
            const auto m = r.numbers(lt, lp, "moment", 3, false);
            if (!f.empty()) load.force = Eigen::Vector3d(f[0], f[1], f[2]);
            if (!m.empty()) load.moment = Eigen::Vector3d(m[0], m[1], m[2]);
            s.model.loads.push_back(load);
        }
    }
    // The default step never exceeds the output interval, with or without a [solver] table.
    s.solver.dt = std::min(s.solver.dt, s.time.outputInterval);
    if (const toml::table* sol = r.table(root, "", "solver", false)) {
        r.checkKeys(*sol, "solver", {"method", "rtol", "atol", "dt", "jacobian", "max_order", "hht_alpha", "fixed_step", "modes", "check_stability", "max_steps", "divergence_limit"});
        parseMethod(r.choice(*sol, "solver", "method", methodNames(), methodName(s.solver.method)), s.solver.method);
        s.solver.rtol = r.optional(*sol, "solver", "rtol", s.solver.rtol);
        s.solver.atol = r.optional(*sol, "solver", "atol", s.solver.atol);
        // the range of dt depends on how the method uses it (fixed_step for dopri5)
        s.solver.fixedStep = r.flag(*sol, "solver", "fixed_step", false);
        s.solver.dt = r.optional(*sol, "solver", "dt", s.solver.dt);
        parseJacobian(r.choice(*sol, "solver", "jacobian", jacobianNames(), jacobianName(s.solver.jacobian)),
                      s.solver.jacobian);
        s.solver.hhtAlpha = r.optional(*sol, "solver", "hht_alpha", 0.0);
        s.solver.checkStability = r.flag(*sol, "solver", "check_stability", true);
        const long defModes = s.solver.modes;
        s.solver.modes = static_cast<int>(r.integer(*sol, "solver", "modes", &defModes));
        const long defOrder = s.solver.maxOrder;
        s.solver.maxOrder = static_cast<int>(r.integer(*sol, "solver", "max_order", &defOrder));
        const long defSteps = s.solver.maxSteps;
        s.solver.maxSteps = r.integer(*sol, "solver", "max_steps", &defSteps);
        s.solver.divergenceLimit = r.optional(*sol, "solver", "divergence_limit", 0.0);
    }
    // A scene that names no method gets gauss6 (the struct's default) and, without a dt too, the
    // step proposed from the link's first frequency when the run starts (SolverOptions::proposeDt)
    const toml::table* given = root.get_as<toml::table>("solver");
    s.solver.proposeDt = !(given && (given->contains("method") || given->contains("dt")));
    s.model.base = readBase(r, r.table(root, "", "base", false));
    const std::vector<ValidationProblem> problems = validate(s.model, s.solver, s.time);
    if (!problems.empty()) r.failProblem(root, problems.front());
}

// Splits "beam.segments[0].E" into ["beam", "segments", "[0]", "E"]. Returns an empty string,
// or what is wrong with the path.
std::string splitPath(const std::string& path, std::vector<std::string>& parts) {
    size_t i = 0;
    while (i < path.size()) {
        if (path[i] == '[') {
            if (parts.empty()) return "an index [k] must follow a key, as in beam.segments[0].E";
            const size_t close = path.find(']', i);
            if (close == std::string::npos) return "unclosed '[': an index is written [k], as in beam.segments[0].E";
            const std::string digits = path.substr(i + 1, close - i - 1);
            if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
                return "index [" + digits + "] must be a whole number k ≥ 0, as in beam.segments[0].E";
            parts.push_back("[" + digits + "]");
            i = close + 1;
        } else {
            size_t end = path.find_first_of(".[]", i);
            if (end == std::string::npos) end = path.size();
            if (end == i) return path[i] == ']' ? "']' without '['" : "empty key name in the path";
            parts.push_back(path.substr(i, end - i));
            i = end;
        }
        if (i < path.size()) {
            if (path[i] == ']') return "']' without '['";
            if (path[i] == '.') {
                ++i;
                if (i == path.size() || path[i] == '.' || path[i] == '[') return "empty key name in the path";
            }
        }
    }
    return parts.empty() ? "empty key path" : "";
}

std::string kindOf(const toml::node& n) {
    if (n.is_table()) return "a table";
    if (n.is_array()) return "an array";
    if (n.is_string()) return "a string";
    if (n.is_integer()) return "an integer";
    if (n.is_floating_point()) return "a float";
    if (n.is_boolean()) return "a boolean";
    return "a date or time";
}

std::string trimmed(const std::string& s) {
    const size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

void applyOverride(toml::table& root, const std::string& assignment, const std::string& file,
                   std::set<std::string>& overridden) {
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || trimmed(assignment.substr(0, eq)).empty())
        throw SceneError(file, 0, 0, assignment, "--set takes key=value, e.g. --set beam.n=12");
    const std::string key = trimmed(assignment.substr(0, eq)), text = assignment.substr(eq + 1);
    const auto bad = [&](const std::string& message) {
        throw SceneError(file + " (--set " + key + ")", 0, 0, key,
                         message + " (--set takes key=value, e.g. --set beam.n=12 or --set beam.segments[0].E=7e10)");
    };
    // [*] sets the key in every element of the array before it (base.joints[*].profile.duration:
    // all joints' durations at once): one override per element, each checked as if written out.
    if (const size_t star = key.find("[*]"); star != std::string::npos) {
        std::vector<std::string> prefix;
        const std::string problem = star == 0 ? "[*] must follow a key, as in base.joints[*].profile.duration"
                                              : splitPath(key.substr(0, star), prefix);
        if (!problem.empty()) bad("--set needs a key path: " + problem);
        if (star + 3 == key.size()) bad("can only set a key of the elements [*], not whole elements");
        const toml::node* node = &root;
        for (const std::string& p : prefix) {
            const toml::node* next = nullptr;
            if (p.front() == '[') {
                if (const toml::array* a = node->as_array()) next = a->get(std::stoul(p.substr(1)));
            } else if (const toml::table* t = node->as_table()) {
                next = t->get(p);
            }
            if (!next) bad("no elements [*] to set: '" + key.substr(0, star) + "' is not in the scene");
            node = next;
        }
        const toml::array* array = node->as_array();
        if (!array) bad("'" + key.substr(0, star) + "' is " + kindOf(*node) + ", not an array: no elements [*] to set");
        if (array->empty()) bad("no elements [*] to set: '" + key.substr(0, star) + "' is empty");
        const size_t count = array->size();  // the elements may be replaced as they are set
        for (size_t k = 0; k < count; ++k)
            applyOverride(root, key.substr(0, star) + "[" + std::to_string(k) + "]" + key.substr(star + 3) + "=" + text,
                          file, overridden);
        return;
    }
    // a bare word (a method, a variant) is a string; anything else is read as TOML, and taken as
    // a string if it is not TOML. Bare words skip the parser's exception, whose first throw in a
    // static executable costs about a millisecond (the unwinder sorts its tables).
    const bool bareWord = !text.empty() && std::isalpha(static_cast<unsigned char>(text[0])) &&
                          text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") ==
                              std::string::npos &&
                          text != "true" && text != "false" && text != "inf" && text != "nan";
    toml::table holder;
    if (bareWord) {
        holder.insert("v", text);
    } else {
        try {
            holder = parseToml("v = " + text, "--set");
        } catch (const toml::parse_error&) {
            holder = toml::table{};
            holder.insert("v", text);  // not TOML: take it as a string
        }
    }
    std::vector<std::string> parts;
    const std::string problem = splitPath(key, parts);
    if (!problem.empty()) bad("--set needs a key path: " + problem);
    toml::node* node = &root;
    std::string walked;  // the path up to `node`
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
        const std::string& p = parts[i];
        if (p.front() == '[') {
            toml::array* a = node->as_array();
            if (!a) bad("'" + walked + "' is " + kindOf(*node) + ", not an array: no element " + p + " to set");
            const size_t idx = static_cast<size_t>(std::stoul(p.substr(1)));
            if (idx >= a->size())
                bad("no element " + p + " to set: '" + walked + "' has " + std::to_string(a->size()) + " element" +
                    (a->size() == 1 ? "" : "s") +
                    (a->empty() ? "" : " (indices 0 to " + std::to_string(a->size() - 1) + ")"));
            node = a->get(idx);
            walked += p;
        } else {
            toml::table* t = node->as_table();
            if (!t) bad("'" + walked + "' is " + kindOf(*node) + ", not a table: it has no key '" + p + "'");
            walked += (walked.empty() ? "" : ".") + p;
            if (!t->contains(p)) {
                if (parts[i + 1].front() == '[') {
                    // the nearest key of that table, as a typo in a file gets
                    std::string best;
                    size_t bestDistance = 4;
                    for (auto&& [k, v] : *t)
                        if (v.is_array() && editDistance(p, std::string(k.str())) < bestDistance)
                            bestDistance = editDistance(p, std::string(k.str())), best = std::string(k.str());
                    const std::string parent = walked.substr(0, walked.size() - p.size());
                    bad("no element " + parts[i + 1] + " to set: '" + walked + "' is not in the scene" +
                        (best.empty() ? "" : "; did you mean '" + parent + best + "'?"));
                }
                t->insert(p, toml::table{});
            }
            node = t->get(p);
        }
    }
    toml::table* target = node->as_table();
    if (parts.back().front() == '[') bad("can only set a key of a table, not a whole element " + parts.back());
    if (!target) bad("'" + walked + "' is " + kindOf(*node) + ", not a table: it has no key '" + parts.back() + "'");
    toml::node* value = holder.get("v");
    value->visit([&](auto&& v) { target->insert_or_assign(parts.back(), v); });
    overridden.insert(key);
}

// For a TOML syntax error on line `line` (1-based) of `text`: the dotted key path being defined
// there, as the Reader names keys ("beam.segments[1].E"), found by following the table headers
// above it. Empty when the line defines no simple key (or is inside a multi-line value).
std::string keyPathAtLine(const std::string& text, int line) {
    const auto isBare = [](const std::string& k) {
        return !k.empty() && k.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.") ==
                                 std::string::npos;
    };
    std::map<std::string, int> arrayCount;  // [[name]] headers seen so far
    std::string table;                      // current table, with indices
    std::istringstream in(text);
    std::string l;
    for (int k = 1; std::getline(in, l) && k <= line; ++k) {
        const std::string t = trimmed(l.substr(0, l.find('#')));
        if (t.size() > 2 && t[0] == '[') {
            const bool isArray = t.rfind("[[", 0) == 0;
            const size_t close = t.find(isArray ? "]]" : "]");
            const std::string name = trimmed(t.substr(isArray ? 2 : 1, close == std::string::npos ? std::string::npos
                                                                      : close - (isArray ? 2 : 1)));
            if (!isBare(name)) return "";
            if (isArray) ++arrayCount[name];
            // Resolve every prefix that names an array of tables to its latest element.
            std::string resolved, plain;
            size_t start = 0;
            while (start <= name.size()) {
                const size_t dot = std::min(name.find('.', start), name.size());
                const std::string part = name.substr(start, dot - start);
                plain += (plain.empty() ? "" : ".") + part;
                resolved += (resolved.empty() ? "" : ".") + part;
                const auto it = arrayCount.find(plain);
                if (it != arrayCount.end() && it->second > 0) resolved += "[" + std::to_string(it->second - 1) + "]";
                start = dot + 1;
            }
            table = resolved;
            if (k == line) return table;
            continue;
        }
        if (k == line) {
            const size_t eq = t.find('=');
            if (eq == std::string::npos) return "";
            const std::string key = trimmed(t.substr(0, eq));
            if (!isBare(key)) return "";
            return table.empty() ? key : table + "." + key;
        }
    }
    return "";
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& sourceName, const std::vector<std::string>& overrides) {
    toml::table root;
    try {
        root = parseToml(text, sourceName);
    } catch (const toml::parse_error& e) {
        const int line = static_cast<int>(e.source().begin.line);
        throw SceneError(sourceName, line, static_cast<int>(e.source().begin.column), keyPathAtLine(text, line),
                         "TOML syntax error: " + std::string(e.description()));
    }
    std::set<std::string> overridden;
    for (const std::string& o : overrides) applyOverride(root, o, sourceName, overridden);
    Scene scene;
    const Reader reader(sourceName, overridden, scene);
    readScene(reader, root, scene);
    return scene;
}

Scene loadScene(const std::string& path, const std::vector<std::string>& overrides) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw SceneError(path, 0, 0, "", "is a directory, not a scene file");
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int reason = errno;  // the system's reason: missing, a permission, ...
        throw SceneError(path, 0, 0, "", "cannot open the scene file: " + std::string(std::strerror(reason)));
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseScene(text.str(), path, overrides);
}

}  // namespace rfem
