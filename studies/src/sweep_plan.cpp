#include "rfem/studies/sweep_plan.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "text_trim.hpp"

namespace rfem::studies {
namespace {

constexpr size_t kMaxPoints = 1000000000;

[[noreturn]] void fail(const std::string& vary, const std::string& why) {
    throw SweepSpecError("--vary " + vary + ": " + why);
}

// A whole number read from the text, or NaN.
double parsedNumber(const std::string& text) {
    const std::string t = trimmed(text);
    if (t.empty()) return NAN;
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || errno == ERANGE) return NAN;
    return v;
}

// The items of "[a, b, c]" split at the commas outside brackets and quotes.
std::vector<std::string> listItems(const std::string& vary, const std::string& spec) {
    std::vector<std::string> items(1);
    int depth = 0;
    char quote = 0;
    for (size_t i = 1; i + 1 < spec.size(); ++i) {
        const char c = spec[i];
        if (quote) {
            if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '[' || c == '{') {
            ++depth;
        } else if (c == ']' || c == '}') {
            --depth;
        } else if (c == ',' && depth == 0) {
            items.emplace_back();
            continue;
        }
        items.back() += c;
    }
    if (quote || depth != 0) fail(vary, "unbalanced brackets or quotes in the list");
    for (std::string& item : items) {
        item = trimmed(item);
        if (item.empty())
            fail(vary, items.size() == 1 ? "empty list: give at least one value, as in [a, b, c]"
                                         : "empty value in the list: values are separated by single commas, as in [a, b, c]");
    }
    return items;
}

}  // namespace

std::string shortestDecimal(double x) {
    if (x == 0.0) return "0";
    char text[40];
    // at least the whole digits, so that 10 reads "10", not "1e+01"
    const double magnitude = std::floor(std::log10(std::abs(x)));
    const int whole = magnitude >= 0 && magnitude < 16 ? static_cast<int>(magnitude) + 1 : 1;
    for (int digits = whole; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, x);
        if (std::strtod(text, nullptr) == x) break;
    }
    return text;
}

SweepAxis parseSweepAxis(const std::string& vary) {
    SweepAxis axis;
    axis.option = vary;
    const size_t eq = vary.find('=');
    if (eq == std::string::npos) fail(vary, "takes KEY=SPEC, e.g. --vary beam.n=[6,12,24] or --vary base.joints[*].profile.duration=2:30:57");
    axis.key = trimmed(vary.substr(0, eq));
    const std::string spec = trimmed(vary.substr(eq + 1));
    if (axis.key.empty()) fail(vary, "no key before '=': takes KEY=SPEC, e.g. --vary beam.n=[6,12,24]");
    if (spec.empty()) fail(vary, "no values after '=': SPEC is [a, b, c], a:b:count or log:a:b:count");
    if (spec.front() == '[') {
        if (spec.back() != ']') fail(vary, "a list ends with ']', as in [a, b, c]");
        axis.values = listItems(vary, spec);
        for (const std::string& v : axis.values) axis.numbers.push_back(parsedNumber(v));
        return axis;
    }
    std::string range = spec;
    if (range.rfind("log:", 0) == 0) axis.logarithmic = true, range = range.substr(4);
    std::vector<std::string> fields(1);
    for (const char c : range) {
        if (c == ':') fields.emplace_back();
        else fields.back() += c;
    }
    if (fields.size() != 3)
        fail(vary, "SPEC is a list [a, b, c], a range a:b:count or log:a:b:count (given: '" + spec + "')");
    const double a = parsedNumber(fields[0]), b = parsedNumber(fields[1]), countValue = parsedNumber(fields[2]);
    if (!std::isfinite(a) || !std::isfinite(b))
        fail(vary, "the range's ends must be finite numbers (given: '" + fields[0] + "', '" + fields[1] + "')");
    if (!(countValue >= 0) || countValue != std::floor(countValue) || countValue > static_cast<double>(kMaxPoints))
        fail(vary, "the range's count must be a whole number 1 … 1e9 (given: '" + trimmed(fields[2]) + "')");
    const size_t count = static_cast<size_t>(countValue);
    if (count == 0) fail(vary, "empty range: count is 0 (a:b:count takes count ≥ 1)");
    if (count == 1 && a != b) fail(vary, "a range of one value needs a = b (a:b:1), or give it as a list [a]");
    if (axis.logarithmic && !(a > 0 && b > 0)) fail(vary, "log:a:b:count needs a > 0 and b > 0");
    for (size_t k = 0; k < count; ++k) {
        double v = b;  // the ends exactly
        if (k == 0) v = a;
        else if (k + 1 < count) {
            const double f = static_cast<double>(k) / static_cast<double>(count - 1);
            v = axis.logarithmic ? a * std::pow(b / a, f) : a + f * (b - a);
            // to 15 significant digits: log:1:100:3 gives 10, not 10.000000000000002
            char text[32];
            std::snprintf(text, sizeof text, "%.15g", v);
            v = std::strtod(text, nullptr);
        }
        axis.numbers.push_back(v);
        axis.values.push_back(shortestDecimal(v));
    }
    return axis;
}

size_t SweepPlan::size() const {
    if (axes.empty()) return 0;
    if (zip) return axes.front().values.size();
    size_t n = 1;
    for (const SweepAxis& a : axes) n *= a.values.size();
    return n;
}

std::vector<size_t> SweepPlan::coordinates(size_t point) const {
    std::vector<size_t> c(axes.size());
    for (size_t k = axes.size(); k-- > 0;) {
        if (zip) {
            c[k] = point;
            continue;
        }
        c[k] = point % axes[k].values.size();
        point /= axes[k].values.size();
    }
    return c;
}

std::vector<std::string> SweepPlan::values(size_t point) const {
    const std::vector<size_t> c = coordinates(point);
    std::vector<std::string> v;
    for (size_t k = 0; k < axes.size(); ++k) v.push_back(axes[k].values[c[k]]);
    return v;
}

std::vector<std::string> SweepPlan::overrides(size_t point) const {
    const std::vector<std::string> v = values(point);
    std::vector<std::string> o;
    for (size_t k = 0; k < axes.size(); ++k) o.push_back(axes[k].key + "=" + v[k]);
    return o;
}

SweepPlan makeSweepPlan(const std::vector<std::string>& varies, bool zip) {
    if (varies.empty()) throw SweepSpecError("--vary: give at least one KEY=SPEC, e.g. --vary beam.n=[6,12,24]");
    SweepPlan plan;
    plan.zip = zip;
    std::set<std::string> keys;
    double points = zip ? 0.0 : 1.0;
    for (const std::string& v : varies) {
        SweepAxis axis = parseSweepAxis(v);
        if (!keys.insert(axis.key).second) fail(v, "the key " + axis.key + " is varied twice");
        if (zip && !plan.axes.empty() && axis.values.size() != plan.axes.front().values.size())
            fail(v, "--zip pairs the values of every --vary, so all need as many: this one has " +
                        std::to_string(axis.values.size()) + ", --vary " + plan.axes.front().option + " has " +
                        std::to_string(plan.axes.front().values.size()));
        points = zip ? static_cast<double>(axis.values.size()) : points * static_cast<double>(axis.values.size());
        if (points > static_cast<double>(kMaxPoints))
            fail(v, "the study would have more than 1e9 points (" + shortestDecimal(points) + ")");
        plan.axes.push_back(std::move(axis));
    }
    return plan;
}

void checkSweepAxes(const Scene& scene, const std::string& sceneName, const SweepPlan& plan) {
    const std::string text = sceneToToml(scene);
    for (const SweepAxis& axis : plan.axes) {
        // a range's values share one type and lie between its ends: the ends stand for it
        const bool range = axis.option.find('[', axis.option.find('=')) == std::string::npos;
        std::set<std::string> seen;
        for (size_t k = 0; k < axis.values.size(); ++k) {
            if (range && k != 0 && k + 1 != axis.values.size()) continue;
            const std::string& value = axis.values[k];
            if (!seen.insert(value).second) continue;
            try {
                (void)parseScene(text, sceneName, {axis.key + "=" + value});
            } catch (const SceneError& e) {
                fail(axis.option, "value " + value + ": " + e.what());
            }
        }
    }
}

}  // namespace rfem::studies
