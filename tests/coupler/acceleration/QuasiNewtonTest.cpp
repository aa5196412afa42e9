// Quasi-Newton and Aitken kernels on small problems whose behaviour is known exactly.
#include "coupler/acceleration/AccelerationFactory.hpp"
#include "coupler/acceleration/AitkenRelaxation.hpp"
#include "coupler/acceleration/IqnIls.hpp"
#include "coupler/acceleration/IqnImvj.hpp"
#include "coupler/acceleration/QrFactorization.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

using namespace systole::acceleration;
using systole::config::PreconditionerKind;
using systole::config::QrFilter;

namespace {

/// A linear fixed-point map H(x) = A x + b whose plain iteration diverges (spectral radius > 1).
struct LinearMap {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  explicit LinearMap(int n, unsigned seed = 7) {
    std::srand(seed);
    a = Eigen::MatrixXd::Random(n, n) * 1.5;
    b = Eigen::VectorXd::Random(n);
  }
  Eigen::VectorXd operator()(const Eigen::VectorXd& x) const { return a * x + b; }
  Eigen::VectorXd fixedPoint() const {
    return (Eigen::MatrixXd::Identity(a.rows(), a.cols()) - a).partialPivLu().solve(b);
  }
};

QuasiNewtonSettings settings(long columns, long reuse, QrFilter filter, double limit,
                             double complementRelaxation = 1.0) {
  return QuasiNewtonSettings{0.1, columns, reuse, filter, limit, complementRelaxation};
}

/// Iterates one window until |r| <= tol; returns the iterations used (each = one H evaluation).
int iterate(Acceleration& acc, const LinearMap& h, Eigen::VectorXd& x, double tol, int max = 100) {
  for (int k = 1; k <= max; ++k) {
    const Eigen::VectorXd out = h(x);
    if ((out - x).norm() <= tol) {
      acc.windowConverged();
      return k;
    }
    x = acc.next(x, out);
  }
  return -1;
}

} // namespace

TEST_CASE("QR updates keep Q R equal to V with orthonormal Q", "[acceleration][qr]") {
  std::srand(3);
  const int n = 20;
  std::vector<Eigen::VectorXd> cols;
  QrFactorization qr;
  for (int j = 0; j < 6; ++j) {
    cols.insert(cols.begin(), Eigen::VectorXd::Random(n));
    REQUIRE(qr.insertFront(cols.front()));
  }
  qr.remove(2);
  cols.erase(cols.begin() + 2);
  qr.remove(4);
  cols.erase(cols.begin() + 4);
  Eigen::MatrixXd v(n, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t j = 0; j < cols.size(); ++j) v.col(static_cast<Eigen::Index>(j)) = cols[j];
  CHECK((qr.q() * qr.r() - v).norm() < 1e-12 * v.norm());
  CHECK((qr.q().transpose() * qr.q() - Eigen::MatrixXd::Identity(4, 4)).norm() < 1e-12);
  CHECK((qr.r().triangularView<Eigen::StrictlyLower>().toDenseMatrix()).norm() == 0.0);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
  const Eigen::VectorXd expected = v.colPivHouseholderQr().solve(b);
  CHECK((qr.solve(b) - expected).norm() < 1e-10);
}

TEST_CASE("QR filters find linearly dependent columns", "[acceleration][qr]") {
  std::srand(5);
  const Eigen::VectorXd a = Eigen::VectorXd::Random(10), b = Eigen::VectorXd::Random(10);
  QrFactorization qr2;
  REQUIRE(qr2.append(a, 1e-3));
  REQUIRE(qr2.append(b, 1e-3));
  CHECK_FALSE(qr2.append(2 * a - b + 1e-6 * Eigen::VectorXd::Random(10), 1e-3)); // QR2 refuses
  CHECK(qr2.cols() == 2);
  QrFactorization qr1;
  qr1.append(a);
  qr1.append(b);
  qr1.append(2 * a - b + 1e-9 * Eigen::VectorXd::Random(10));
  const auto weak = qr1.weakColumns(1e-3); // QR1 finds it by its tiny diagonal entry
  REQUIRE(weak.size() == 1);
  CHECK(weak[0] == 2);
}

TEST_CASE("IQN-ILS solves an n-dimensional linear fixed point in at most n+1 iterations",
          "[acceleration][iqn]") {
  for (int n : {3, 8, 15}) {
    const LinearMap h(n);
    IqnIls acc(settings(50, 0, QrFilter::Qr1, 1e-14),
               Preconditioner(PreconditionerKind::Constant, {n}));
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    const int k = iterate(acc, h, x, 1e-9);
    INFO("n = " << n);
    CHECK(k > 0);
    // n+1 secant steps span the space: iteration n+2 evaluates H at the exact fixed point.
    CHECK(k <= n + 2);
    CHECK((x - h.fixedPoint()).norm() < 1e-8);
  }
}

TEST_CASE("complement relaxation keeps the n+1 bound of both quasi-Newton methods",
          "[acceleration][iqn]") {
  // With J_0 = -omega I instead of -I the iterates still span the Krylov space of the residual
  // map (a scaled start does not change it), so a linear map is still solved in n+1 steps, up to
  // rounding: the small complement steps make V worse conditioned (measured at omega 0.05, n 8:
  // the step n+1 lands at |r| = 5.5e-8 from |r0| = 1.7, against 1.2e-14 with omega 1), hence the
  // tolerance 1e-6 here.
  for (double omega : {0.05, 0.3})
    for (int n : {3, 8}) {
      const LinearMap h(n);
      IqnIls ils(settings(50, 0, QrFilter::Qr1, 1e-14, omega),
                 Preconditioner(PreconditionerKind::Constant, {n}));
      IqnImvj imvj(settings(50, 0, QrFilter::Qr1, 1e-14, omega),
                   Preconditioner(PreconditionerKind::Constant, {n}), systole::config::ImvjRestart::None, 8);
      for (Acceleration* acc : {static_cast<Acceleration*>(&ils), static_cast<Acceleration*>(&imvj)}) {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
        const int k = iterate(*acc, h, x, 1e-6);
        INFO(acc->name() << " omega = " << omega << " n = " << n);
        CHECK(k > 0);
        CHECK(k <= n + 2);
        CHECK((x - h.fixedPoint()).norm() < 1e-5);
      }
    }
}

TEST_CASE("complement relaxation relaxes only the residual the columns do not span",
          "[acceleration][iqn]") {
  // Two unknowns, one column V = (1, 0): the step along e_1 is the secant one, the e_2 part of
  // the residual gets omega times a full step. Hand computation below.
  const double omega = 0.25;
  IqnIls acc(settings(50, 0, QrFilter::Qr2, 1e-10, omega), Preconditioner(PreconditionerKind::Constant, {2}));
  const Eigen::Vector2d x0(0.0, 0.0), out0(1.0, 2.0); // r0 = (1, 2)
  const Eigen::Vector2d x1 = acc.next(x0, out0);      // no history: 0.1-relaxation
  CHECK((x1 - Eigen::Vector2d(0.1, 0.2)).norm() < 1e-15);
  const Eigen::Vector2d out1(3.1, 2.2);               // r1 = (3, 2): V = r1 - r0 = (2, 0)
  // a = argmin |V a + r1| = -1.5; W = out1 - out0 = (2.1, 0.2); x~1 + W a = (-0.05, 1.9);
  // unexplained r1 + V a = (0, 2) gets (1 - omega) of it taken back: (-0.05, 1.9 - 1.5).
  const Eigen::Vector2d x2 = acc.next(x1, out1);
  CHECK((x2 - Eigen::Vector2d(-0.05, 0.4)).norm() < 1e-14);
}

TEST_CASE("IQN-ILS with reuse starts a new window from the old secant information",
          "[acceleration][iqn]") {
  const int n = 6;
  LinearMap h(n);
  auto firstIterate = [&](long reuse) {
    IqnIls acc(settings(50, reuse, QrFilter::Qr2, 1e-10), Preconditioner(PreconditionerKind::Constant, {n}));
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    REQUIRE(iterate(acc, h, x, 1e-10) > 0);
    h.b *= 2.0; // next window: same operator, other right-hand side
    const Eigen::VectorXd next = acc.next(x, h(x));
    const Eigen::VectorXd relaxed = 0.1 * h(x) + 0.9 * x;
    const double error = (next - h.fixedPoint()).norm();
    h.b /= 2.0;
    return std::make_pair((next - relaxed).norm(), error);
  };
  const auto [withoutReuseDiff, withoutReuseError] = firstIterate(0);
  const auto [withReuseDiff, withReuseError] = firstIterate(1);
  CHECK(withoutReuseDiff < 1e-14); // no history: plain initial relaxation
  CHECK(withReuseDiff > 1e-3);
  // The reused columns span the space, so the first step lands on the new fixed point.
  CHECK(withReuseError < 1e-8);
  CHECK(withoutReuseError > 1e-2);
}

TEST_CASE("IQN-IMVJ carries the Jacobian into the next window", "[acceleration][iqn]") {
  const int n = 6;
  LinearMap h(n);
  IqnImvj acc(settings(50, 0, QrFilter::Qr2, 1e-10), Preconditioner(PreconditionerKind::Constant, {n}),
              systole::config::ImvjRestart::None, 8);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  const int first = iterate(acc, h, x, 1e-10);
  CHECK(first > 0);
  CHECK(first <= n + 2);
  h.b *= -1.5;
  const int second = iterate(acc, h, x, 1e-9);
  // The Jacobian of window 1 is exact for a linear map: window 2 needs one step plus the check.
  CHECK(second == 2);
  CHECK(acc.storedWindows() == 1);
  CHECK((x - h.fixedPoint()).norm() < 1e-8);
}

TEST_CASE("IQN-IMVJ restart keeps the stored Jacobian bounded", "[acceleration][iqn]") {
  const int n = 4;
  LinearMap h(n);
  IqnImvj acc(settings(50, 0, QrFilter::Qr2, 1e-10), Preconditioner(PreconditionerKind::Constant, {n}),
              systole::config::ImvjRestart::LastWindow, 3);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int w = 0; w < 10; ++w) {
    h.b = Eigen::VectorXd::Random(n);
    REQUIRE(iterate(acc, h, x, 1e-9) > 0);
    CHECK(acc.storedWindows() <= 3);
  }
}

TEST_CASE("Aitken on a scalar contraction matches the hand-computed sequence", "[acceleration][aitken]") {
  // H(x) = -0.5 x + 3, fixed point 2. From x0 = 0 with w0 = 0.5:
  //   r0 = 3, x1 = 0 + 0.5 * 3 = 1.5;  r1 = H(1.5) - 1.5 = 0.75
  //   w1 = -w0 r0 (r1 - r0) / (r1 - r0)^2 = -0.5 * 3 / (-2.25) = 2/3 = 1 / (1 - H'),
  //   x2 = 1.5 + (2/3) 0.75 = 2: for a linear scalar map the secant factor is exact.
  AitkenRelaxation acc(0.5, Preconditioner(PreconditionerKind::Constant, {1}));
  auto h = [](double x) { return -0.5 * x + 3.0; };
  Eigen::VectorXd x(1), out(1);
  x << 0.0;
  out << h(x[0]);
  x = acc.next(x, out);
  CHECK(acc.relaxation() == 0.5);
  CHECK(x[0] == Approx(1.5));
  out << h(x[0]);
  x = acc.next(x, out);
  CHECK(acc.relaxation() == Approx(2.0 / 3.0));
  CHECK(x[0] == Approx(2.0).epsilon(1e-14));
  // A new window starts again from the initial factor.
  acc.windowConverged();
  out << h(x[0]) + 1.0;
  acc.next(x, out);
  CHECK(acc.relaxation() == 0.5);
}

TEST_CASE("the preconditioner weighs data blocks by their scale", "[acceleration]") {
  Preconditioner p(PreconditionerKind::Residual, {2, 1});
  Eigen::VectorXd r(3), x(3);
  r << 3, 4, 100;
  x << 1, 1, 1;
  CHECK(p.update(r, x, true));
  CHECK(p.weights()[0] == Approx(0.2));
  CHECK(p.weights()[1] == Approx(0.01));
  Preconditioner sum(PreconditionerKind::ResidualSum, {3});
  sum.update(r, x, true);
  sum.update(r, x, false);
  CHECK(sum.weights()[0] == Approx(1.0 / (2 * r.norm())));
  CHECK_THROWS(Preconditioner(PreconditionerKind::Constant, {1, 2}, {1.0}));
}
