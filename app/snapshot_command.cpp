#include "snapshot_command.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "rfem/studies/atomic_file.hpp"
#include "adequacy_report.hpp"
#include "offscreen_images.hpp"
#include "video/video_encoder.hpp"
#include "render/camera_frames.hpp"
#include "render/camera_framing.hpp"
#include "render/assets.hpp"
#include "render/link_fields.hpp"
#include "plot/color_bar.hpp"
#include "render/manipulator_draw_list.hpp"
#include "render/png_text.hpp"
#include "rfem/adequacy.hpp"
#include "rfem/base_motion.hpp"
#include "rfem/preflight.hpp"
#include "rfem/scene.hpp"
#include "rfem/studies/provenance.hpp"
#include "rfem/studies/trace_csv.hpp"

namespace rfem::app {
namespace {

// Thrown for bad input; caught once, printed, exit status 2.
struct BadInput : std::runtime_error {
    using std::runtime_error::runtime_error;
};

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string formatSeconds(double t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g s", t);
    return text;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The caption of a 3D picture, as long as fits: ImGui's default font is 7 px a character.
std::string captionFor(int width, const std::string& title, const std::string& time, double magnify,
                       double sectionScale, render::CameraFrame frame) {
    char details[160], brief[64];
    std::snprintf(details, sizeof details, "t = %s   deformation x%.3g, sections x%.3g   camera in %s", time.c_str(),
                  magnify, sectionScale, render::cameraFrameName(frame));
    std::snprintf(brief, sizeof brief, "t = %s  x%.3g  camera %s", time.c_str(), magnify,
                  frame == render::CameraFrame::Fixed ? "{0}" : frame == render::CameraFrame::Base ? "{r}" : "tip");
    const auto fits = [&](const std::string& text) { return 7 * static_cast<int>(text.size()) + 20 <= width; };
    const std::string full = title + "   " + details;
    if (fits(full)) return full;
    if (fits(details)) return details;
    return brief;
}

// The output's directory must exist: checked before a long solve, not after.
void checkOutputDirectory(const std::string& outputPath) {
    const size_t slash = outputPath.find_last_of('/');
    if (slash == std::string::npos) return;
    const std::string directory = slash == 0 ? "/" : outputPath.substr(0, slash);
    struct stat st {};
    if (::stat(directory.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        throw BadInput("cannot write " + outputPath + ": no directory " + directory);
}

// The times to render, from --time / --times / --every.
std::vector<double> requestedTimes(const SnapshotCommandOptions& o, const Scene& scene) {
    std::vector<double> times;
    if (!o.timesList.empty()) {
        std::stringstream in(o.timesList);
        std::string item;
        while (std::getline(in, item, ',')) {
            size_t used = 0;
            double t = 0.0;
            try {
                t = std::stod(item, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used == 0 || used != item.size()) throw BadInput("--times: '" + item + "' is not a time in seconds");
            times.push_back(t);
        }
        if (times.empty()) throw BadInput("--times needs at least one time");
    } else if (o.every > 0.0) {
        const double end = std::isnan(o.time) ? scene.time.end : o.time;
        // the count is checked before it is converted: end / every may not fit a long
        const double images = std::floor(end / o.every + 1e-9);
        if (!(images <= 100000.0)) throw BadInput("--every " + formatSeconds(o.every) + " makes more than 100000 images");
        const long count = std::lround(images);
        for (long k = 0; k <= count; ++k) times.push_back(static_cast<double>(k) * o.every);
    } else if (!std::isnan(o.time)) {
        times.push_back(o.time);
    } else {
        throw BadInput("give the time to show: --time T, --times T1,T2,... or --every DT");
    }
    for (double t : times)
        if (!std::isfinite(t) || t < 0.0) throw BadInput("times must be finite and >= 0, not " + std::to_string(t));
    return times;
}

// --size WxH into width and height.
void applySize(SnapshotCommandOptions& o) {
    if (o.size.empty()) return;
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(o.size.c_str(), "%dx%d%c", &w, &h, &tail) != 2)
        throw BadInput("--size must be WxH in pixels (e.g. 640x360), not '" + o.size + "'");
    o.width = w, o.height = h;
}

void validate(const SnapshotCommandOptions& o) {
    if (o.outputPath.empty() == o.videoPath.empty())
        throw BadInput("give either -o out.png (pictures) or --video out.mp4|out.gif (a video), not both or neither");
    if (!o.videoPath.empty()) {
        if (videoFormatOf(o.videoPath).empty())
            throw BadInput("--video must name a .mp4 or .gif file, not '" + o.videoPath + "'");
        if (!(o.every > 0.0)) throw BadInput("--video needs --every DT (the time between frames, 1/DT frames per second)");
    } else if (!endsWith(o.outputPath, ".png")) {
        throw BadInput("the output must be a .png file, not '" + o.outputPath + "'");
    }
    if (o.width < 16 || o.width > 8192 || o.height < 16 || o.height > 8192)
        throw BadInput("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " is outside 16..8192");
    if (o.samples < 0 || o.samples > 16) throw BadInput("--samples must lie in 0..16");
    if (!std::isfinite(o.every) || o.every < 0.0) throw BadInput("--every must be > 0");
    if (!o.timesList.empty() && o.every > 0.0) throw BadInput("--times and --every exclude each other");
    if (!o.tracesPath.empty() && !o.plot) throw BadInput("--traces feeds --plot; add --plot");
}

std::string readTextFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw BadInput("cannot read " + path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Samples up to the last requested time: from the solver or from a trace CSV.
std::vector<Sample> solveOrRead(const SnapshotCommandOptions& o, const Scene& scene, const Model& model,
                                double lastTime) {
    if (!o.tracesPath.empty()) {
        try {
            return studies::parseTraceCsv(readTextFile(o.tracesPath), o.tracesPath);
        } catch (const BadInput&) {
            throw;
        } catch (const std::runtime_error& e) {
            throw BadInput(e.what());
        }
    }
    if (lastTime <= 0.0) {  // t = 0: at rest, nothing to integrate
        Sample rest;
        rest.y.assign(static_cast<size_t>(model.stateSize()), 0.0);
        return {rest};
    }
    TimeGrid grid = scene.time;
    grid.end = lastTime;
    grid.outputInterval = std::min(grid.outputInterval, lastTime);
    RunControl control;
    control.keepStates = !o.plot;  // the picture draws the link's shape
    control.elementRotations = warningsNeedRotations(scene);
    RunResult result = integrate(model, scene.solver, grid, control);
    double peakRotation = 0.0;
    for (const Sample& s : result.samples) peakRotation = std::max(peakRotation, s.elementRotation);
    printAdequacyWarnings("snapshot", scene, model, peakRotation, result.omegaMax);
    if (result.status != RunStatus::Ok)
        throw std::runtime_error("the integration stopped before t = " + formatSeconds(lastTime) + ": " +
                                 statusName(result.status) + ": " + result.message);
    return std::move(result.samples);
}

// The pre-flight estimate of the run solveOrRead() makes (it keeps every sample, with its
// state for a 3D view): warnings said, false (after saying why) when it cannot fit.
bool fitsThisMachine(const SnapshotCommandOptions& o, const Scene& scene, double lastTime) {
    TimeGrid grid = scene.time;
    grid.end = lastTime;
    grid.outputInterval = std::min(grid.outputInterval, lastTime);
    PreflightRequest request;
    request.bytesPerKeptSample = sampleBytes(scene.model.n, !o.plot || warningsNeedRotations(scene));
    const PreflightReport report = preflight(scene.model, scene.solver, grid, request);
    for (const PreflightFinding& w : report.warnings) std::cerr << "rfem snapshot: warning: " << w.key << ": " << w.message << "\n";
    for (const PreflightFinding& r : report.refusals) std::cerr << "rfem snapshot: refused: " << r.key << ": " << r.message << "\n";
    return report.refusals.empty();
}

const Sample& nearestSample(const std::vector<Sample>& samples, double t) {
    const auto later = std::lower_bound(samples.begin(), samples.end(), t,
                                        [](const Sample& s, double time) { return s.t < time; });
    if (later == samples.begin()) return *later;
    if (later == samples.end()) return samples.back();
    return (later->t - t) < (t - std::prev(later)->t) ? *later : *std::prev(later);
}

plot::TipTraces tracesOf(const std::vector<Sample>& samples) {
    plot::TipTraces traces;
    for (const Sample& s : samples) {
        traces.t.push_back(s.t);
        traces.U2.push_back(s.tip.U2);
        traces.U3.push_back(s.tip.U3);
        traces.theta.push_back(s.tip.theta);
        traces.U.push_back(s.tip.U);
    }
    return traces;
}

// --magnify: a number >= 0, or "auto" (returned as a negative value).
double parseMagnify(const std::string& text) {
    if (text == "auto") return -1.0;
    size_t used = 0;
    double value = -1.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(value) || value < 0.0)
        throw BadInput("--magnify must be 'auto' or a number >= 0 (1 is true scale), not '" + text + "'");
    return value;
}

// "auto": the largest scale up to 10 at which no shown tip moves more than L/10.
double autoMagnify(const std::vector<const Sample*>& shown, double linkLength) {
    double largest = 0.0;
    for (const Sample* s : shown) largest = std::max(largest, std::hypot(s->tip.U2, s->tip.U3, s->tip.U));
    const double limit = 0.1 * linkLength;
    return largest * 10.0 <= limit ? 10.0 : std::max(1.0, limit / largest);
}

// The drawn tip over the `seconds` before t (at most some 120 points), as the frame shows it.
std::vector<Eigen::Vector3d> tipTrail(const Model& model, const std::vector<Sample>& samples, double t, double seconds,
                                      double magnify, render::CameraFrame frame) {
    if (seconds <= 0.0) return {};
    const auto first = std::lower_bound(samples.begin(), samples.end(), t - seconds,
                                        [](const Sample& a, double time) { return a.t < time; });
    const auto last = std::upper_bound(samples.begin(), samples.end(), t + 1e-12,
                                       [](double time, const Sample& a) { return time < a.t; });
    const long count = last - first;
    if (count < 2) return {};
    const long stride = std::max(1L, count / 120);
    std::vector<render::TipPoint> tips;
    for (long k = 0; k < count; k += stride) {
        const Sample& s = first[k];
        const std::vector<double> q = render::coordinatesOfState(model, s.y);
        tips.push_back({s.t, render::drawnTip(model, s.t, q.data(), magnify)});
    }
    const Sample& end = *(last - 1);  // the trail reaches the tip drawn now
    if (tips.back().t < end.t) {
        const std::vector<double> q = render::coordinatesOfState(model, end.y);
        tips.push_back({end.t, render::drawnTip(model, end.t, q.data(), magnify)});
    }
    return render::trailInFrame(frame, model, tips, evaluateBase(model.definition().base, t).A0);
}

}  // namespace

std::string sequenceFileName(const std::string& outputPath, int index) {
    char number[16];
    std::snprintf(number, sizeof number, "_%04d", index);
    const std::string stem = endsWith(outputPath, ".png") ? outputPath.substr(0, outputPath.size() - 4) : outputPath;
    return stem + number + ".png";
}

int snapshotCommand(const SnapshotCommandOptions& givenOptions) {
    SnapshotCommandOptions options = givenOptions;
    Scene scene;
    std::vector<double> times;
    render::CameraSpec cameraSpec;
    render::CameraFrame cameraFrame = render::CameraFrame::Fixed;
    render::LinkField field = render::LinkField::None;
    double magnify = -1.0;  // < 0: automatic
    try {
        applySize(options);
        validate(options);
        checkOutputDirectory(options.videoPath.empty() ? options.outputPath : options.videoPath);
        scene = loadScene(options.scenePath, options.overrides);
        times = requestedTimes(options, scene);
        magnify = parseMagnify(options.magnify);
        const std::string cameraError = render::parseCameraSpec(options.camera, cameraSpec);
        if (!cameraError.empty()) throw BadInput(cameraError);
        const std::string frameError = render::parseCameraFrame(options.frame, cameraFrame);
        if (!frameError.empty()) throw BadInput("--frame: " + frameError);
        const std::string fieldError = render::parseLinkField(options.color, field);
        if (!fieldError.empty()) throw BadInput("--color: " + fieldError);
        if (!std::isfinite(options.trail) || options.trail < 0.0 || options.trail > 1e4)
            throw BadInput("--trail must lie in 0..10000 s");
    } catch (const std::exception& e) {  // SceneError or BadInput
        std::cerr << "rfem snapshot: " << e.what() << "\n";
        return 2;
    }
    const bool sequence = !options.timesList.empty() || options.every > 0.0;
    const double lastTime = *std::max_element(times.begin(), times.end());
    if (options.tracesPath.empty() && lastTime > 0.0 && !fitsThisMachine(options, scene, lastTime)) return 2;
    const Model model(scene.model);

    std::vector<Sample> samples;
    try {
        samples = solveOrRead(options, scene, model, lastTime);
    } catch (const BadInput& e) {
        std::cerr << "rfem snapshot: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "rfem snapshot: " << e.what() << "\n";
        return 3;
    }
    if (samples.empty()) {
        std::cerr << "rfem snapshot: " << options.tracesPath << " holds no samples\n";
        return 2;
    }

    if (magnify < 0.0) {
        std::vector<const Sample*> shown;
        for (double t : times) shown.push_back(&nearestSample(samples, t));
        magnify = autoMagnify(shown, model.division().length);
    }

    try {
        render::loadAssetsColorMap();
    } catch (const std::exception& e) {
        std::cerr << "rfem snapshot: " << e.what() << "\n";
        return 4;
    }
    const auto renderStart = std::chrono::steady_clock::now();
    double contextSeconds = 0.0;
    std::vector<render::RgbaImage> images;
    std::unique_ptr<VideoEncoder> video;  // frames go to ffmpeg as they are drawn, not kept
    try {
        video = options.videoPath.empty() ? nullptr
                                          : std::make_unique<VideoEncoder>(options.videoPath, options.width,
                                                                           options.height, 1.0 / options.every);
    } catch (const VideoError& e) {
        std::cerr << "rfem snapshot: " << e.what() << "\n";
        return 2;
    }
    const auto emit = [&](render::RgbaImage image) {
        if (video) video->addFrame(image);
        else images.push_back(std::move(image));
    };
    try {
        OffscreenImages offscreen(options.width, options.height, options.samples);
        contextSeconds = secondsSince(renderStart);
        if (options.plot) {
            const plot::TipTraces traces = tracesOf(samples);
            for (double t : times) {
                plot::TipPanelOptions panel;
                panel.title = scene.title + "  -  tip traces up to t = " + formatSeconds(t);
                panel.tEnd = std::max({scene.time.end, samples.back().t, t});
                panel.showUpTo = t + 1e-9;
                panel.cursor = t;
                emit(offscreen.tracePanel(traces, panel));
            }
        } else {
            render::ManipulatorStyle style;
            style.magnify = magnify;
            style.gridStep = 0.0;  // the grid follows the framed subject, in the camera's frame
            std::vector<render::ManipulatorDrawing> drawings;
            std::vector<std::vector<double>> fields;  // at the SDEs, per shown time
            double fieldLo = 0.0, fieldHi = 0.0;      // one scale for the whole sequence
            for (double t : times) {
                const Sample* s = &nearestSample(samples, t);
                const std::vector<double> q = render::coordinatesOfState(model, s->y);
                fields.push_back(render::sdeFieldValues(model, q.data(), field));
                for (double v : fields.back()) fieldLo = std::min(fieldLo, v), fieldHi = std::max(fieldHi, v);
            }
            if (!(fieldHi > fieldLo)) fieldHi = fieldLo + 1.0;
            for (size_t k = 0; k < times.size(); ++k) {
                const Sample* s = &nearestSample(samples, times[k]);
                const std::vector<double> q = render::coordinatesOfState(model, s->y);
                render::ManipulatorStyle shown = style;
                if (field != render::LinkField::None) {
                    shown.fieldAtSdes = &fields[k];
                    shown.fieldLo = fieldLo, shown.fieldHi = fieldHi;
                }
                const std::vector<Eigen::Vector3d> trail = tipTrail(model, samples, s->t, options.trail, magnify, cameraFrame);
                shown.tipTrail = &trail;
                drawings.push_back(render::buildManipulatorDrawing(model, s->t, q.data(), shown));
            }
            // one framing for the whole sequence: the camera holds still in its frame
            const render::Bounds subject = render::framingSubject(cameraFrame, drawings);
            const std::vector<Eigen::Vector3d> points = render::framingPoints(cameraFrame, drawings);
            const render::Camera camera =
                render::frameCamera(cameraSpec, subject, static_cast<double>(options.width) / options.height, &points);
            render::RenderOptions renderOptions;
            renderOptions.lit = !options.flat;
            for (size_t k = 0; k < drawings.size(); ++k) {
                render::DrawList list =
                    render::expressedIn(drawings[k].list, render::cameraFrameToWorld(cameraFrame, drawings[k]));
                render::addFramedGrid(list, cameraFrame, subject, style.gridColor);
                // a thumbnail (narrower than 160 px) has no room for the caption nor the colour bar
                const bool thumbnail = options.width < 160;
                const std::string caption = thumbnail ? std::string() : captionFor(options.width, scene.title,
                                                       formatSeconds(nearestSample(samples, times[k]).t), magnify,
                                                       style.sectionScale, cameraFrame);
                const auto colorBar = [&](ImDrawList* drawList, ImVec2 display) {
                    if (field == render::LinkField::None || thumbnail) return;
                    const float font = ImGui::GetFontSize();
                    const float barHeight = std::min(0.3f * display.y, 12.0f * font);
                    plot::drawColorBar(drawList, ImVec2(display.x - 0.6f * font, display.y - 0.6f * font),
                                       ImVec2(0.9f * font, barHeight), render::linkFieldName(field),
                                       render::linkFieldUnit(field), fieldLo, fieldHi,
                                       [](double s, float* rgb) { render::fieldColor(s, 0.0, 1.0, rgb); });
                };
                emit(offscreen.scene(list, camera, renderOptions, caption, colorBar));
            }
        }
        if (video) video->finish();
    } catch (const VideoError& e) {
        std::cerr << "rfem snapshot: " << e.what() << "\n";
        return 5;
    } catch (const std::exception& e) {
        std::cerr << "rfem snapshot: cannot render: " << e.what() << "\n";
        return 4;
    }
    if (video) {
        if (!options.quiet)
            std::printf("wrote %s (%d frames, %dx%d, %.3g frames/s, deformation x%.3g) in %.3f s without the solve\n",
                        options.videoPath.c_str(), video->frames(), options.width, options.height, 1.0 / options.every,
                        magnify, secondsSince(renderStart));
        return 0;
    }

    const double drawSeconds = secondsSince(renderStart) - contextSeconds;
    const auto writeStart = std::chrono::steady_clock::now();
    const render::PngText provenance = studies::pngText(studies::provenanceOf(options.scenePath, options.overrides, scene));
    for (size_t k = 0; k < images.size(); ++k) {
        const std::string path = sequence ? sequenceFileName(options.outputPath, static_cast<int>(k)) : options.outputPath;
        try {
            studies::writeFileAtomically(path, render::withPngText(render::encodePng(images[k]), provenance));
        } catch (const std::exception& e) {
            std::cerr << "rfem snapshot: " << e.what() << "\n";
            return 2;
        }
        if (!options.quiet) {
            std::printf("wrote %s (%dx%d, t = %s", path.c_str(), options.width, options.height,
                        formatSeconds(nearestSample(samples, times[k]).t).c_str());
            if (!options.plot) std::printf(", deformation x%.3g", magnify);
            std::printf(")\n");
        }
    }
    if (!options.quiet)
        std::printf("rendered %zu image%s in %.3f s without the solve: GL context %.3f s, drawing %.3f s, "
                    "PNG encoding and writing %.3f s\n",
                    images.size(), images.size() == 1 ? "" : "s", secondsSince(renderStart), contextSeconds,
                    drawSeconds, secondsSince(writeStart));
    return 0;
}

}  // namespace rfem::app
