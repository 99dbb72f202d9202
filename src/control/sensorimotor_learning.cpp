#include "gazelab/control/sensorimotor_learning.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <bit>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>
#include <string>

namespace gazelab {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

nlohmann::json vector_json(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

Eigen::VectorXd json_vector(const nlohmann::json& j, Eigen::Index size, const std::string& what) {
  const auto values = j.get<std::vector<double>>();
  require(static_cast<Eigen::Index>(values.size()) == size,
          what + ": " + std::to_string(values.size()) + " values, expected " + std::to_string(size));
  return Eigen::Map<const Eigen::VectorXd>(values.data(), size);
}

// Row by row.
nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) rows.push_back(vector_json(m.row(r).transpose()));
  return rows;
}

Eigen::MatrixXd json_matrix(const nlohmann::json& j, Eigen::Index rows, Eigen::Index cols, const std::string& what) {
  require(j.is_array() && static_cast<Eigen::Index>(j.size()) == rows,
          what + ": expected " + std::to_string(rows) + " rows");
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) m.row(r) = json_vector(j[r], cols, what).transpose();
  return m;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------------

InverseJacobianRls::InverseJacobianRls(int n_q, int n_s, RlsOptions options)
    : options_(options), C_(Eigen::MatrixXd::Zero(n_q, n_s)) {
  require(n_q > 0 && n_s > 0, "InverseJacobianRls: n_q and n_s must be positive");
  require(options.p0 > 0.0, "InverseJacobianRls: p0 must be positive");
  require(options.lambda_f > 0.0 && options.lambda_f <= 1.0, "InverseJacobianRls: lambda_f must be in (0, 1]");
  require(options.min_excitation >= 0.0, "InverseJacobianRls: min_excitation must not be negative");
  const bool forward = options.fit == RlsOptions::Fit::forward;
  if (forward) J_ = Eigen::MatrixXd::Zero(n_s, n_q);
  P_ = options.p0 * Eigen::MatrixXd::Identity(forward ? n_q : n_s, forward ? n_q : n_s);
}

bool InverseJacobianRls::update(const Eigen::VectorXd& ds, const Eigen::VectorXd& dq) {
  require(ds.size() == C_.cols() && dq.size() == C_.rows(), "InverseJacobianRls::update: wrong sizes");
  if (!(ds.norm() >= options_.min_excitation) || !dq.allFinite() || !ds.allFinite()) return false;  // also NaN
  const bool forward = options_.fit == RlsOptions::Fit::forward;
  // One RLS step of y ≈ B x: forward x = Δq, y = Δs, B = J; inverse x = Δs, y = Δq, B = C.
  const Eigen::VectorXd& x = forward ? dq : ds;
  const Eigen::VectorXd& y = forward ? ds : dq;
  Eigen::MatrixXd& B = forward ? J_ : C_;
  const double lambda = options_.lambda_f;
  const Eigen::VectorXd Px = P_ * x;
  const Eigen::VectorXd k = Px / (lambda + x.dot(Px));
  B += (y - B * x) * k.transpose();
  P_ = (P_ - k * Px.transpose()) / lambda;
  P_ = 0.5 * (P_ + P_.transpose());  // rounding would otherwise let P drift off symmetric
  ++samples_;
  if (forward) invert();
  return true;
}

void InverseJacobianRls::invert() {
  // Eq. 8's C = J⁻¹, as the pseudo-inverse: a direction J has not been excited in yet (after a single pair, say)
  // stays out of C rather than entering it at the size of the prior's residue.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J_, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(sv.size());
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv[i] > 1e-6 * sv[0] && sv[i] > 0.0) inv[i] = 1.0 / sv[i];
  C_ = svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
}

double InverseJacobianRls::relative_error(const Eigen::MatrixXd& truth) const {
  require(truth.rows() == C_.rows() && truth.cols() == C_.cols(), "InverseJacobianRls::relative_error: wrong size");
  const double scale = truth.norm();
  require(scale > 0.0, "InverseJacobianRls::relative_error: the truth is zero");
  return (C_ - truth).norm() / scale;
}

nlohmann::json InverseJacobianRls::to_json() const {
  const bool forward = options_.fit == RlsOptions::Fit::forward;
  nlohmann::json j = {{"n_q", C_.rows()},
                      {"n_s", C_.cols()},
                      {"fit", forward ? "forward" : "inverse"},
                      {"p0", options_.p0},
                      {"lambda_f", options_.lambda_f},
                      {"min_excitation", options_.min_excitation},
                      {"samples", samples_},
                      {"C", matrix_json(C_)},
                      {"P", matrix_json(P_)}};
  if (forward) j["J"] = matrix_json(J_);
  return j;
}

InverseJacobianRls InverseJacobianRls::from_json(const nlohmann::json& j) {
  RlsOptions o;
  o.p0 = j.at("p0").get<double>();
  o.lambda_f = j.at("lambda_f").get<double>();
  o.min_excitation = j.at("min_excitation").get<double>();
  const std::string fit = j.value("fit", std::string("inverse"));
  require(fit == "forward" || fit == "inverse", "fit: expected forward or inverse, got " + fit);
  o.fit = fit == "forward" ? RlsOptions::Fit::forward : RlsOptions::Fit::inverse;
  const int n_q = j.at("n_q").get<int>(), n_s = j.at("n_s").get<int>();
  InverseJacobianRls rls(n_q, n_s, o);
  rls.samples_ = j.at("samples").get<int>();
  rls.C_ = json_matrix(j.at("C"), n_q, n_s, "C");
  const bool forward = o.fit == RlsOptions::Fit::forward;
  rls.P_ = json_matrix(j.at("P"), forward ? n_q : n_s, forward ? n_q : n_s, "P");
  if (forward) rls.J_ = json_matrix(j.at("J"), n_s, n_q, "J");
  return rls;
}

// ---------------------------------------------------------------------------------------------------------------------

ExplorationNoise::ExplorationNoise(int dims, ExplorationOptions options)
    : dims_(dims), options_(options), rng_(options.seed, "exploration") {
  require(dims > 0, "ExplorationNoise: dims must be positive");
  require(options.sigma0 >= 0.0 && options.floor >= 0.0, "ExplorationNoise: sigma0 and floor must not be negative");
}

double ExplorationNoise::sigma() const {
  if (options_.half_life <= 0.0) return options_.sigma0;
  return std::max(options_.floor, options_.sigma0 * std::exp2(-steps_ / options_.half_life));
}

Eigen::VectorXd ExplorationNoise::next() {
  const double half_width = std::sqrt(3.0) * sigma();  // a uniform on [-a, a] has std a / √3
  Eigen::VectorXd eta(dims_);
  for (int i = 0; i < dims_; ++i) eta(i) = half_width * rng_.uniform(-1.0, 1.0);
  ++steps_;
  return eta;
}

// ---------------------------------------------------------------------------------------------------------------------

NeuralGas::NeuralGas(int n_in, int n_out, NeuralGasOptions options) : n_in_(n_in), n_out_(n_out), options_(options) {
  require(n_in > 0 && n_out > 0, "NeuralGas: n_in and n_out must be positive");
  require(options.units > 0, "NeuralGas: units must be positive");
  require(options.epsilon_initial > 0.0 && options.epsilon_final > 0.0 && options.lambda_initial > 0.0 &&
              options.lambda_final > 0.0,
          "NeuralGas: epsilon and lambda must be positive");
  require(options.soft_lambda > 0.0, "NeuralGas: soft_lambda must be positive");
  require(options.recent_capacity >= 0, "NeuralGas: recent_capacity must not be negative");
}

double NeuralGas::annealed(double initial, double final) const {
  if (options_.anneal_samples <= 0) return final;
  const double t = std::min(1.0, static_cast<double>(samples_) / options_.anneal_samples);
  return initial * std::pow(final / initial, t);
}

double NeuralGas::epsilon() const { return annealed(options_.epsilon_initial, options_.epsilon_final); }
double NeuralGas::lambda() const { return annealed(options_.lambda_initial, options_.lambda_final); }

std::vector<int> NeuralGas::ranks(const Eigen::VectorXd& x) const {
  std::vector<double> d2(units_.size());
  for (size_t i = 0; i < units_.size(); ++i) d2[i] = (x - units_[i].centre).squaredNorm();
  std::vector<int> order(units_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d2[a] < d2[b]; });  // ties: lower index
  std::vector<int> rank(units_.size());
  for (size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<int>(k);
  return rank;
}

Eigen::VectorXd NeuralGas::unit_prediction(const Unit& u, const Eigen::VectorXd& x) const {
  if (!options_.local_linear) return u.output;
  return u.output + u.jacobian * (x - u.centre);
}

void NeuralGas::train(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  require(x.size() == n_in_ && y.size() == n_out_, "NeuralGas::train: wrong sizes");
  if (static_cast<int>(units_.size()) < options_.units) {
    units_.push_back({x, y, Eigen::MatrixXd::Zero(n_out_, n_in_)});
  } else {
    const double eps = epsilon(), lam = lambda();
    const double delta = 1e-12 * (1.0 + x.squaredNorm());
    const std::vector<int> rank = ranks(x);
    for (size_t i = 0; i < units_.size(); ++i) {
      const double rate = eps * std::exp(-rank[i] / lam);
      if (rate < 1e-15) continue;  // beyond the neighbourhood: the update would vanish in rounding
      Unit& u = units_[i];
      const Eigen::VectorXd dx = x - u.centre;
      const Eigen::VectorXd err = y - unit_prediction(u, x);
      u.output += rate * err;
      if (options_.local_linear) {
        u.jacobian += (rate / (dx.squaredNorm() + delta)) * err * dx.transpose();
        // The anchor moves along the unit's own map, so relocating the centre leaves its affine map as it was.
        u.output += u.jacobian * (rate * dx);
      }
      u.centre += rate * dx;
    }
  }
  ++samples_;
  if (options_.recent_capacity > 0) {
    recent_.push_back({x, y});
    while (static_cast<int>(recent_.size()) > options_.recent_capacity) recent_.pop_front();
  }
}

Eigen::VectorXd NeuralGas::predict(const Eigen::VectorXd& x) const {
  require(x.size() == n_in_, "NeuralGas::predict: wrong size");
  if (units_.empty()) return Eigen::VectorXd::Zero(n_out_);
  const std::vector<int> rank = ranks(x);
  if (options_.prediction == NeuralGasOptions::Prediction::winner) {
    const auto winner = std::find(rank.begin(), rank.end(), 0) - rank.begin();
    return unit_prediction(units_[winner], x);
  }
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(n_out_);
  double total = 0.0;
  for (size_t i = 0; i < units_.size(); ++i) {
    const double h = std::exp(-rank[i] / options_.soft_lambda);
    sum += h * unit_prediction(units_[i], x);
    total += h;
  }
  return sum / total;
}

nlohmann::json NeuralGas::to_json() const {
  const auto& o = options_;
  nlohmann::json units = nlohmann::json::array();
  for (const Unit& u : units_)
    units.push_back(
        {{"centre", vector_json(u.centre)}, {"output", vector_json(u.output)}, {"jacobian", matrix_json(u.jacobian)}});
  nlohmann::json recent = nlohmann::json::array();
  for (const Sample& s : recent_) recent.push_back({{"x", vector_json(s.x)}, {"y", vector_json(s.y)}});
  return {{"n_in", n_in_},
          {"n_out", n_out_},
          {"options",
           {{"units", o.units},
            {"epsilon_initial", o.epsilon_initial},
            {"epsilon_final", o.epsilon_final},
            {"lambda_initial", o.lambda_initial},
            {"lambda_final", o.lambda_final},
            {"anneal_samples", o.anneal_samples},
            {"local_linear", o.local_linear},
            {"prediction", o.prediction == NeuralGasOptions::Prediction::soft ? "soft" : "winner"},
            {"soft_lambda", o.soft_lambda},
            {"recent_capacity", o.recent_capacity}}},
          {"samples", samples_},
          {"units", units},
          {"recent", recent}};
}

NeuralGas NeuralGas::from_json(const nlohmann::json& j) {
  const auto& jo = j.at("options");
  NeuralGasOptions o;
  o.units = jo.at("units").get<int>();
  o.epsilon_initial = jo.at("epsilon_initial").get<double>();
  o.epsilon_final = jo.at("epsilon_final").get<double>();
  o.lambda_initial = jo.at("lambda_initial").get<double>();
  o.lambda_final = jo.at("lambda_final").get<double>();
  o.anneal_samples = jo.at("anneal_samples").get<int>();
  o.local_linear = jo.at("local_linear").get<bool>();
  const auto prediction = jo.at("prediction").get<std::string>();
  require(prediction == "winner" || prediction == "soft", "NeuralGas: prediction must be winner or soft");
  o.prediction = prediction == "soft" ? NeuralGasOptions::Prediction::soft : NeuralGasOptions::Prediction::winner;
  o.soft_lambda = jo.at("soft_lambda").get<double>();
  o.recent_capacity = jo.at("recent_capacity").get<int>();
  const int n_in = j.at("n_in").get<int>(), n_out = j.at("n_out").get<int>();
  NeuralGas gas(n_in, n_out, o);
  gas.samples_ = j.at("samples").get<long>();
  require(j.at("units").size() <= static_cast<size_t>(o.units), "NeuralGas: more units than options.units");
  for (const auto& ju : j.at("units"))
    gas.units_.push_back({json_vector(ju.at("centre"), n_in, "centre"), json_vector(ju.at("output"), n_out, "output"),
                          json_matrix(ju.at("jacobian"), n_out, n_in, "jacobian")});
  for (const auto& js : j.at("recent"))
    gas.recent_.push_back({json_vector(js.at("x"), n_in, "x"), json_vector(js.at("y"), n_out, "y")});
  return gas;
}

// ---------------------------------------------------------------------------------------------------------------------

Vor::Vor(VorOptions options) : options_(options), gain_(options.gain) {
  require(options.timeout > 0.0, "Vor: timeout must be positive (infinity: never)");
  require(options.freeze_samples == 0 || options.freeze_samples >= 2, "Vor: freeze_samples must be 0 or at least 2");
  require(options.fade > 0.0 && options.fade_in > 0.0, "Vor: fade and fade_in must be positive");
  require(options.gain_min <= options.gain_max, "Vor: gain_min above gain_max");
}

void Vor::advance(double t) {
  if (!std::isfinite(clock_)) clock_ = t;
  if (t <= clock_) return;
  // The status holds from clock_ until the timeout runs out, if it does within (clock_, t]: the fade is exact
  // whatever the rate of the calls.
  const bool frozen = options_.freeze_samples > 0 && repeats_ + 1 >= options_.freeze_samples;
  const double deadline = have_sample_ && !frozen ? last_t_ + options_.timeout : -1.0;
  const auto fade = [&](double from, double to, bool out) {
    if (to <= from) return;
    if (out)
      weight_ *= std::exp(-(to - from) / options_.fade);
    else
      weight_ = 1.0 - (1.0 - weight_) * std::exp(-(to - from) / options_.fade_in);
  };
  if (!have_sample_ || frozen) {
    fade(clock_, t, true);
  } else {
    fade(clock_, std::min(t, deadline), false);
    fade(std::max(clock_, deadline), t, true);
  }
  stalled_ = !have_sample_ || frozen || t > deadline;
  clock_ = t;
}

void Vor::on_gyro(double t, double omega) {
  if ((have_sample_ && t < last_t_) || !std::isfinite(omega)) return;
  advance(t);
  // Bit for bit: a frozen driver repeats the very same double.
  repeats_ =
      have_sample_ && std::bit_cast<std::uint64_t>(omega) == std::bit_cast<std::uint64_t>(omega_) ? repeats_ + 1 : 0;
  omega_ = omega;
  last_t_ = t;
  have_sample_ = true;
  stalled_ = options_.freeze_samples > 0 && repeats_ + 1 >= options_.freeze_samples;
}

double Vor::command(double t) {
  advance(t);
  return have_sample_ ? -gain_ * omega_ * weight_ : 0.0;
}

void Vor::on_slip(double t, double slip) {
  advance(t);
  const double previous = last_slip_t_;
  last_slip_t_ = t;
  // Only while the reflex is fully engaged: a partly faded output would teach g to make up for the fade.
  if (!options_.learn_gain || stalled_ || weight_ < 0.95 || !std::isfinite(previous) || !std::isfinite(slip)) return;
  const double dt = std::clamp(t - previous, 0.0, 0.1);
  gain_ = std::clamp(gain_ + options_.learning_rate * slip * omega_ * dt, options_.gain_min, options_.gain_max);
}

// ---------------------------------------------------------------------------------------------------------------------

double PdOnDifference::update(double a, double b, double dt) {
  const double e = a - b;
  const double de = have_previous_ && dt > 0.0 ? (e - previous_) / dt : 0.0;
  previous_ = e;
  have_previous_ = true;
  return kp_ * e + kd_ * de;
}

}  // namespace gazelab
