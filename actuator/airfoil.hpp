#pragma once
/// actuator/airfoil.hpp — section aerodynamics: tabulated polars over 360° and the analytic polar
/// (DESIGN.md §5). Angles are in radians at the interface; files hold degrees (docs/AIRFOILS.md).
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace gyro::actuator {

struct SectionCoefficients {
  double cl = 0.0, cd = 0.0, cm = 0.0;
};

/// What a blade element asks of its section: lift, drag and quarter-chord moment coefficients at an
/// angle of attack (any real value; wrapped into −π…π), a Reynolds number and a Mach number.
class Polar {
 public:
  virtual ~Polar() = default;
  virtual SectionCoefficients at(double alpha_rad, double reynolds, double mach) const = 0;
  virtual std::string name() const = 0;
};

/// Wrap an angle into [−π, π).
double wrap_angle(double a_rad);

/// Prandtl–Glauert factor 1/√(1 − M²), with M capped at 0.9 so the factor stays finite (2.29) for a
/// section that meets transonic speeds; beyond that the model itself no longer holds.
double prandtl_glauert(double mach);

/// One (Reynolds, Mach) table: α strictly increasing and covering −180°…180°.
struct PolarTable {
  double reynolds = 0.0, mach = 0.0;
  std::vector<double> alpha_rad, cl, cd, cm;
  SectionCoefficients at(double alpha_rad) const;  // linear in α
};

/// Tables at several Reynolds and Mach numbers. Interpolation: linear in α; linear in log Re between
/// the two bracketing tables of a Mach group (held at the end values outside); linear in Mach between
/// groups. Outside the Mach range of the data, cl and cm are scaled by Prandtl–Glauert from the
/// nearest group (β_data/β), which with Mach-0 tables alone is the classical correction.
class AirfoilTable final : public Polar {
 public:
  AirfoilTable(std::string name, std::vector<PolarTable> tables);
  SectionCoefficients at(double alpha_rad, double reynolds, double mach) const override;
  std::string name() const override { return name_; }
  const std::vector<PolarTable>& tables() const { return tables_; }

 private:
  struct MachGroup {
    double mach;
    std::vector<const PolarTable*> by_reynolds;  // ascending Re
  };
  SectionCoefficients in_group(const MachGroup& g, double alpha_rad, double reynolds) const;
  std::string name_;
  std::vector<PolarTable> tables_;
  std::vector<MachGroup> groups_;  // ascending Mach
};

/// Read a table file (format in docs/AIRFOILS.md). Throws core::ConfigError naming the file, the line
/// and what was expected.
AirfoilTable load_airfoil_table(const std::string& path);
/// The same from a stream; `path` names it in errors (the fuzz target's entry).
AirfoilTable parse_airfoil_table(std::istream& in, const std::string& path);

/// The analytic alternative: cl = a (α − α0) up to the stall angle where it reaches ±cl_max, drag
/// δ0 + δ1 α_e + δ2 α_e² (α_e = α − α0). Past stall the section is a flat plate (Hoerner, Fluid-Dynamic
/// Lift 1985: cl = sin 2α_e, normal-force coefficient 2 at 90°, so cd = δ0 + 2 sin² α_e), its drag
/// never below the polar's value at the stall angle so drag does not drop at stall. Reynolds and Mach are
/// ignored apart from Prandtl–Glauert on the lift slope when `compressible` is set.
struct AnalyticPolarParams {
  double lift_slope_per_rad = 5.73;
  double zero_lift_alpha_rad = 0.0;
  double cl_max = 1.2;
  double delta0 = 0.0085, delta1 = -0.0226, delta2 = 0.45;  // VPM M16 blade (DESIGN.md §11)
  bool compressible = false;
};

class AnalyticPolar final : public Polar {
 public:
  explicit AnalyticPolar(AnalyticPolarParams p, std::string name = "analytic");
  SectionCoefficients at(double alpha_rad, double reynolds, double mach) const override;
  std::string name() const override { return name_; }
  const AnalyticPolarParams& params() const { return p_; }

 private:
  AnalyticPolarParams p_;
  std::string name_;
};

}  // namespace gyro::actuator
