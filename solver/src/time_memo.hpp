// A model's values at the last few times, kept per use and thread: a collocation step evaluates
// the right-hand side at the same three stage times in every Newton iteration (and its Jacobian
// at one of them), so what depends on the time alone (the base pose, the frame's motion) is
// formed once per stage time.
#pragma once

#include <cstdint>

namespace rfem {

template <class Value, int kSlots = 4>
class TimeMemo {
public:
    /// The value of model `model` (its instance number, from 1) at time t [s]: evaluate(t), or
    /// the one kept from an earlier call at the same model and time.
    template <class Evaluate>
    const Value& at(std::uint64_t model, double t, Evaluate evaluate) {
        for (int k = 0; k < kSlots; ++k)
            if (model_[k] == model && t_[k] == t) return value_[k];
        next_ = (next_ + 1) % kSlots;
        model_[next_] = model;
        t_[next_] = t;
        value_[next_] = evaluate(t);
        return value_[next_];
    }

private:
    std::uint64_t model_[kSlots] = {};  // 0: empty (models count from 1)
    double t_[kSlots] = {};
    Value value_[kSlots];
    int next_ = 0;
};

}  // namespace rfem
