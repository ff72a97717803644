// planar_replay ROBOT MU LOG.csv [OUT.csv]: replays a wmrsim run's logged wheel speeds
// through the planar Coulomb reference model, from the log's first pose and velocity.
//
// LOG.csv is a wmrsim log.csv, best written per physics step (scenario key
// `log: {rate: physics}`); its columns are found by header name: t, x, y, theta, v, v_lat,
// w, wheel_w_l, wheel_w_r. The model steps at most kMaxStep, imposing wheel speeds
// interpolated linearly between rows, and writes t,x,y,theta,v,v_lat,w at each row's
// time (theta wrapped to (-pi, pi] as in the log) to OUT.csv, or to stdout. A summary,
// with the parameters used and how far the log's path ends from the model's, goes to
// stderr. Exit codes: 0 ok, 2 bad input, 4 the model failed.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tests/validation/planar_coulomb_model.h"
#include "tests/validation/planar_robots.h"

namespace wmr::validation {
namespace {

constexpr double kMaxStep = 1e-4;  // the model's largest step [s] (its error: the header)

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string text(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

double number(std::string_view field, const std::string& where) {
  while (!field.empty() && (field.front() == ' ' || field.front() == '\t')) field.remove_prefix(1);
  while (!field.empty() && (field.back() == ' ' || field.back() == '\t' || field.back() == '\r')) {
    field.remove_suffix(1);
  }
  double value = 0.0;
  const auto result = std::from_chars(field.data(), field.data() + field.size(), value);
  if (result.ec != std::errc() || result.ptr != field.data() + field.size() ||
      !std::isfinite(value)) {
    throw BadInput(where + ": not a finite number (got '" + std::string(field) + "')");
  }
  return value;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  while (true) {
    const std::size_t comma = line.find(',');
    fields.push_back(line.substr(0, comma));
    if (comma == std::string_view::npos) return fields;
    line.remove_prefix(comma + 1);
  }
}

struct LogRow {
  double t, x, y, theta, v, v_lat, w, wheel_w_l, wheel_w_r;
};

std::vector<LogRow> read_log(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw BadInput(path.string() + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw BadInput(path.string() + ": empty, no header row");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string_view> header = split(line);
  constexpr std::array<const char*, 9> kNames{"t",     "x", "y",         "theta",    "v",
                                              "v_lat", "w", "wheel_w_l", "wheel_w_r"};
  std::array<std::size_t, 9> column{};
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    const auto found = std::find(header.begin(), header.end(), kNames[i]);
    if (found == header.end()) {
      throw BadInput(path.string() + ":1: no column '" + kNames[i] + "' in the header");
    }
    column[i] = static_cast<std::size_t>(found - header.begin());
  }
  std::vector<LogRow> rows;
  for (int line_number = 2; std::getline(in, line); ++line_number) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string_view> fields = split(line);
    if (fields.size() != header.size()) {
      throw BadInput(path.string() + ":" + std::to_string(line_number) + ": " +
                     std::to_string(fields.size()) + " fields, the header has " +
                     std::to_string(header.size()));
    }
    std::array<double, 9> value{};
    for (std::size_t i = 0; i < kNames.size(); ++i) {
      value[i] = number(fields[column[i]],
                        path.string() + ":" + std::to_string(line_number) + ": " + kNames[i]);
    }
    rows.push_back(
        {value[0], value[1], value[2], value[3], value[4], value[5], value[6], value[7], value[8]});
    if (rows.size() > 1 && !(rows.back().t > rows[rows.size() - 2].t)) {
      throw BadInput(path.string() + ":" + std::to_string(line_number) + ": t must increase (got " +
                     text(rows.back().t) + " after " + text(rows[rows.size() - 2].t) + ")");
    }
  }
  if (rows.size() < 2) throw BadInput(path.string() + ": needs at least 2 rows after the header");
  return rows;
}

double wrap(double angle) {
  const double wrapped = std::remainder(angle, 2 * std::numbers::pi);
  return wrapped <= -std::numbers::pi ? wrapped + 2 * std::numbers::pi : wrapped;
}

int run(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::cerr << "usage: planar_replay ROBOT MU LOG.csv [OUT.csv]\n"
                 "  ROBOT: paper_wmr | skid_steer\n";
    return 2;
  }
  const std::string robot_name = argv[1];
  RobotEntry entry;
  if (robot_name == "paper_wmr") {
    entry = paper_wmr();
  } else if (robot_name == "skid_steer") {
    entry = skid_steer();
  } else {
    throw BadInput("ROBOT must be paper_wmr or skid_steer (got '" + robot_name + "')");
  }
  const double mu = number(argv[2], "MU");
  if (mu < 0.0) throw BadInput("MU must be >= 0 (got " + text(mu) + ")");
  const PlanarRobot robot = planar_robot(entry, mu);
  const std::vector<LogRow> rows = read_log(argv[3]);

  std::cerr << "planar_replay: " << entry.name << ": m " << text(robot.mass) << " kg, COM ("
            << text(robot.com_x) << ", " << text(robot.com_y) << ") m, height "
            << text(robot.com_height) << " m, yaw inertia about the COM " << text(robot.yaw_inertia)
            << " kg m^2, wheel spin inertia " << text(robot.wheels.front().spin_inertia)
            << " kg m^2, mu " << text(mu) << "; " << rows.size() << " rows\n";

  const LogRow& first = rows.front();
  PlanarCoulombModel model(robot, {first.x, first.y, first.theta}, {first.v, first.v_lat, first.w});
  std::ostringstream out;
  out << "t,x,y,theta,v,v_lat,w\n";
  const auto write_row = [&](double t) {
    const PlanarPose& pose = model.pose();
    const PlanarVelocity velocity = model.velocity();
    out << text(t) << ',' << text(pose.x) << ',' << text(pose.y) << ',' << text(wrap(pose.theta))
        << ',' << text(velocity.v) << ',' << text(velocity.v_lat) << ',' << text(velocity.w)
        << '\n';
  };
  write_row(first.t);
  double max_gap = 0.0;  // between the log's and the model's positions [m]
  double longest_row_step = 0.0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const LogRow& a = rows[k - 1];
    const LogRow& b = rows[k];
    const double interval = b.t - a.t;
    longest_row_step = std::max(longest_row_step, interval);
    const int steps = std::max(1, static_cast<int>(std::ceil(interval / kMaxStep - 1e-9)));
    const double dt = interval / steps;
    for (int j = 1; j <= steps; ++j) {
      // The speed at the end of each step, which the model's implicit step imposes.
      const double s = static_cast<double>(j) / steps;
      model.step(dt, a.wheel_w_l + s * (b.wheel_w_l - a.wheel_w_l),
                 a.wheel_w_r + s * (b.wheel_w_r - a.wheel_w_r));
    }
    write_row(b.t);
    max_gap = std::max(max_gap, std::hypot(model.pose().x - b.x, model.pose().y - b.y));
  }
  const LogRow& last = rows.back();
  std::cerr << "planar_replay: after " << text(last.t - first.t) << " s the log ends "
            << text(std::hypot(model.pose().x - last.x, model.pose().y - last.y))
            << " m from the model (at most " << text(max_gap) << " m on the way), heading "
            << text(wrap(last.theta - model.pose().theta)) << " rad off\n";
  if (longest_row_step > 0.0021) {
    std::cerr << "planar_replay: warning: rows up to " << text(longest_row_step)
              << " s apart: the wheel speeds between them are interpolated; log with "
                 "`log: {rate: physics}` for a faithful replay\n";
  }

  if (argc == 5) {
    // Written to a temporary name and renamed, so no half-written file keeps the name.
    const std::filesystem::path target = argv[4];
    std::filesystem::path temporary = target;
    temporary += ".tmp";
    {
      std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
      file << out.str();
      file.close();
      if (!file) throw BadInput(temporary.string() + ": cannot write");
    }
    std::filesystem::rename(temporary, target);
  } else {
    std::cout << out.str();
  }
  return 0;
}

}  // namespace
}  // namespace wmr::validation

int main(int argc, char** argv) {
  try {
    return wmr::validation::run(argc, argv);
  } catch (const wmr::validation::BadInput& e) {
    std::cerr << "planar_replay: error: " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "planar_replay: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "planar_replay: internal error: " << e.what() << '\n';
    return 4;
  }
}
