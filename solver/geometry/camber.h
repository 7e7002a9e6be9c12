// SPDX-License-Identifier: GPL-3.0-or-later
// Camber-line families behind one interface (docs/theory.md §2). Every line is per unit
// chord: x = x/c in [0, 1] from luff to leech, z = z/c the offset from the chord to
// LEEWARD, scaled so that max z = camber ratio f/c.
#pragma once
#include <memory>
#include <string>

namespace telltale::geometry {

enum class CamberFamily {
  kNacaA08,      ///< NACA 6-series mean line, a = 0.8 (draft fixed by the family, ~51.5%)
  kCircularArc,  ///< circular arc (draft fixed at 50%)
  kParabolic,    ///< two-piece parabola with its maximum at the chosen draft
};

/// "naca_a08", "circular_arc", "parabolic" (the names a project file uses).
std::string to_string(CamberFamily family);
/// Inverse of to_string; throws ValidationError naming the unknown value.
CamberFamily camber_family_from_string(const std::string& name);

/// A camber line z(x) with its slope, per unit chord.
class CamberLine {
 public:
  virtual ~CamberLine() = default;
  /// Offset from the chord line, z/c, at x/c in [0, 1] (clamped outside).
  virtual double z(double x) const = 0;
  /// Slope dz/dx at x/c in [0, 1]; finite everywhere (see each family for the ends).
  virtual double slope(double x) const = 0;
  /// Maximum of z over [0, 1] (the camber ratio f/c).
  virtual double camber_ratio() const = 0;
  /// x/c of the maximum camber (the draft position).
  virtual double draft_fraction() const = 0;
  virtual CamberFamily family() const = 0;
};

/// NACA a-series mean line with a = 0.8 (Abbott & von Doenhoff, Theory of Wing
/// Sections, 1959, ch. 4, the a-series mean-line formula):
/// uniform loading back to x/c = a, then linear to zero at the leech. The design
/// lift coefficient is chosen so that max z = camber ratio: per unit Cl_i the max
/// camber is 0.067943 at x/c = 0.5153 (validation B1 quotes 0.06794 at 0.515).
class NacaA08MeanLine final : public CamberLine {
 public:
  explicit NacaA08MeanLine(double camber_ratio);
  double z(double x) const override;
  /// The slope is logarithmically infinite at x = 0; it is evaluated at
  /// x >= 1e-9 there (about 1.85 Cl_i, the tangent at 1e-9 chord).
  double slope(double x) const override;
  double camber_ratio() const override { return camber_ratio_; }
  double draft_fraction() const override { return max_camber_location(); }
  CamberFamily family() const override { return CamberFamily::kNacaA08; }
  /// Ideal (design) section lift coefficient Cl_i = camber ratio / max_camber_per_unit_cl().
  double ideal_cl() const { return ideal_cl_; }

  static constexpr double kA = 0.8;
  /// Max camber of the unit-Cl_i line, found numerically once (golden section).
  static double max_camber_per_unit_cl();
  static double max_camber_location();
  /// The unit-Cl_i line itself (the a-series formula with Cl_i = 1).
  static double z_unit_cl(double x);
  static double slope_unit_cl(double x);

 private:
  double camber_ratio_;
  double ideal_cl_;
};

/// Circular arc through (0,0) and (1,0) with sagitta f: radius R = (1/4 + f^2) / (2 f),
/// z = sqrt(R^2 - (x - 1/2)^2) - (R - f). The end slope is +/- 1 / (2 sqrt(R^2 - 1/4)):
/// the end tangent makes the angle 2 atan(2 f) with the chord (tangent-chord angle =
/// twice the inscribed angle atan(2f) from the chord end to the arc's top). f = 0 is flat.
class CircularArcCamber final : public CamberLine {
 public:
  explicit CircularArcCamber(double camber_ratio);
  double z(double x) const override;
  double slope(double x) const override;
  double camber_ratio() const override { return f_; }
  double draft_fraction() const override { return 0.5; }
  CamberFamily family() const override { return CamberFamily::kCircularArc; }
  double radius() const { return radius_; }

 private:
  double f_;
  double radius_;  // per unit chord; +inf when flat
};

/// Two parabolas joined at the draft d with zero slope (C1, curvature jumps at d):
/// z = f (1 - ((d - x)/d)^2) for x <= d, z = f (1 - ((x - d)/(1 - d))^2) for x >= d.
/// Entry slope 2f/d, exit slope -2f/(1-d); d = 0.5 is the single parabola 4 f x (1 - x).
class ParabolicCamber final : public CamberLine {
 public:
  ParabolicCamber(double camber_ratio, double draft_fraction);
  double z(double x) const override;
  double slope(double x) const override;
  double camber_ratio() const override { return f_; }
  double draft_fraction() const override { return d_; }
  CamberFamily family() const override { return CamberFamily::kParabolic; }

 private:
  double f_;
  double d_;
};

/// Limits a camber line accepts (SailPlan validation uses them).
inline constexpr double kMaxCamberRatio = 0.3;
inline constexpr double kMinDraftFraction = 0.05;
inline constexpr double kMaxDraftFraction = 0.95;

/// Builds a line of the family; draft_fraction is used by kParabolic only (the other
/// families fix it). Throws ValidationError when f or d is out of range.
std::unique_ptr<CamberLine> make_camber_line(CamberFamily family, double camber_ratio,
                                             double draft_fraction = 0.5);

}  // namespace telltale::geometry
