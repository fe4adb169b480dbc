// Small helpers shared by the aero blocks (all used before t=0).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "superblock/sdk/block.hpp"
#include "superblock/sdk/params.hpp"

namespace superblock::aero {

ParamSpec param(std::string name, ParamKind kind, nlohmann::json default_value, std::string unit,
                std::string doc, std::vector<std::string> choices = {});

std::string num(double v);

// Sets input i to `width`, or throws Error(Width) at the block naming the port and the reason.
void requireIn(Widths& w, int i, int width, const Location& where, const std::string& port,
               const std::string& reason);

// A metric value: a scalar for one element, else an array.
nlohmann::json perElement(const Eigen::VectorXd& v);

}  // namespace superblock::aero
