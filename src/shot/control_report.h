// What `strider control` shows of a control signal: a plot of the three
// signals over time with the ground path they drive, a CSV, and a summary.
#pragma once
#include <string>

#include "compose/picture.h"
#include "control/control_signal.h"

namespace strider {

Picture control_plot(const ControlSignal& signal, const std::string& title);
// time_s, sideways_m_s, forward_m_s, turn_deg_s, x_m, z_m per frame.
std::string control_csv(const ControlSignal& signal);
// "12.0 s, 720 frames; forward -0.5..2.5 m/s, ...; path 14.2 m"
std::string control_summary(const ControlSignal& signal);

}  // namespace strider
