// A run one call at a time: a model, its settings, the time and the state, advanced on demand.
// integrate() is built on it; embedders (the viewer, Python, co-simulation) can start from any
// time and state, advance, inspect and change the state between calls.
#pragma once

#include <memory>
#include <stdexcept>
#include <vector>

#include "rfem/integrators.hpp"

namespace rfem {

class Stepper;

/// The integration could not continue; what() says why, time() where [s].
class IntegrationError : public std::runtime_error {
public:
    IntegrationError(const std::string& message, double time) : std::runtime_error(message), time_(time) {}
    double time() const { return time_; }

private:
    double time_;
};

/// The state of one run of `model` (kept by reference: it must outlive the simulation). The
/// state is y = [q_1, q̇_1, q_2, q̇_2, …], 12 per RFE (model.hpp); [m, rad, m/s, rad/s].
class Simulation {
public:
    /// Starts at time t0 [s] from y0 (12n values; empty: at rest, undeformed). Fixed-step
    /// methods round solver.dt to divide `outputInterval` [s], so that the times t0 + k·interval
    /// are step ends. Throws std::invalid_argument when the settings fail validate() or y0 has
    /// the wrong size, IntegrationError when the method cannot start (e.g. modal at large n).
    /// With model.coordinates = "planar" the method integrates the in-plane coordinates only
    /// (Model::planarView); y0 and reset() must then have no out-of-plane component.
    Simulation(const Model& model, const SolverOptions& options, double outputInterval, double t0 = 0.0,
               const std::vector<double>& y0 = {});
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    /// Advances to t > time() [s]. Throws IntegrationError; the state is then where the method
    /// stopped, and only reset() continues.
    void advanceTo(double t);
    /// Replaces the time and state (12n values) and forgets past steps. Throws
    /// std::invalid_argument for a wrong size, IntegrationError if the method cannot restart.
    void reset(double t, const std::vector<double>& y);
    /// Exact variant: re-expresses rotation vectors far from the origin (Model::reparametrize)
    /// and restarts the method there. Returns whether any changed.
    bool reparametrize();

    double time() const { return t_; }                      ///< [s]
    const std::vector<double>& state() const { return y_; }  ///< 12n values.
    const Model& model() const { return model_; }
    const SolverOptions& options() const { return options_; }
    RunStats stats() const;  ///< Counters so far (cpuSeconds left 0: the caller times).
    /// model.coordinates = "planar": the axis of {r} (0 or 1) normal to the plane the state
    /// stays in (its other coordinates are zero, see Model::inPlaneEnergies); else −1.
    int planeNormal() const { return planeNormal_; }

private:
    const Model& model_;
    SolverOptions options_;
    double t_ = 0.0;
    std::vector<double> y_;
    std::unique_ptr<Stepper> stepper_;  // null for a rigid link (no state)
    // model.coordinates = "planar": the method integrates `planar_`'s reduced state z_, and y_
    // is its embedding (the out-of-plane coordinates zero)
    std::unique_ptr<Model> planar_;
    std::vector<double> z_;
    int planeNormal_ = -1;
    void enterPlanar(const std::vector<double>& y);
};

}  // namespace rfem
