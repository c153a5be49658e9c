"""Lubricated running-in of a rolling-sliding line contact: the load-sharing model.

After Akbarzadeh & Khonsari (J. Tribol. 130, 2008; thesis section 2.5.5 and 5.5), on the
load-sharing concept of Johnson, Greenwood & Poon (Wear 19, 1972) as used by Gelinck &
Schipper (Tribol. Int. 33, 2000):

* F_N = F_H + F_C (eq. 2.18) with F_H = F_N/gamma1, F_C = F_N/gamma2, 1 = 1/gamma1 + 1/gamma2
  (eq. 2.19).
* The film carries F_N/gamma1 as a smooth EHL line contact of modulus E'/gamma1: its central
  film thickness h_c is Pan & Hamrock's formula (J. Tribol. 111, 1989),
  h_c/R = 2.922 W^-0.166 U^0.692 G^0.470 with W = w/(E' R), U = eta0 u_m/(E' R), G = alpha E'
  (E' = 2 E*, u_m the mean entrainment speed), alpha from the Roelands law.
* The asperities carry F_N/gamma2. In JGP the scaled modulus E'/gamma2 is that of the bulk
  (macroscopic, Hertzian) deformation under the asperity pressure: the nominal contact of
  F_N/gamma2 at E'/gamma2 has the full-load Hertz width, so the asperity pressure acts on
  A_n = 2 b L. The micro-contacts themselves deform with the material's E* and H: a
  Greenwood-Williamson sum (eq. 2.21) over the summit heights z at separation h_c,
  interference w = z - h_c + y_s (eq. 2.20), with the elastic, elastic-plastic and fully
  plastic asperity laws of Zhao, Maietta & Chang (J. Tribol. 122, 2000; thesis eq. 2.2-2.4
  for a circular contact, c_h = 1). (Scaling the micro-contact modulus by 1/gamma2 as well
  would cancel gamma2 from the elastic asperity equation, fixing the separation at that of
  the dry contact and leaving no solution when the smooth film is thicker.)
* gamma1 follows from both parts giving the same separation; the asperity share rises
  monotonically with gamma1 while the GW load falls, so the root is unique.
* Running-in: every contact passage, the summits in contact lose their plastic interference
  beyond the first-yield interference w1 (ZMC) and wear by Archard's law, dz = k_D p ds with
  the asperity mean pressure p and the sliding distance of the passage 2 b |u1 - u2|/u1;
  the rough roller (body 1, the worn one) passes u1/(2 pi R1) times a second. The summit
  heights are taken as the surface heights of the composite (sum) surface, y_s = 0 (GW's
  simplification), so that Ra and Rq follow from the same height classes.

Units: mm, N, MPa, s; densities per mm^2; viscosity MPa*s.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd
from scipy.optimize import brentq
from scipy.special import ndtr

from ...analytic import hertz_line

#: Gaussian surfaces: Rq = sqrt(pi/2) Ra.
RQ_PER_RA = math.sqrt(math.pi / 2.0)
#: ZMC: fully plastic from w2 = 54 w1 (Zhao, Maietta & Chang 2000).
PLASTIC_RATIO = 54.0


def roelands_alpha(viscosity: float, index: float, reference_pressure: float, limit_viscosity: float) -> float:
    """Pressure-viscosity coefficient at p = 0 of the Roelands law [1/MPa]:
    eta = eta0 exp(ln(eta0/eta_inf) ((1 + p/p_R)^Z - 1)), so alpha = Z ln(eta0/eta_inf)/p_R."""
    return index * math.log(viscosity / limit_viscosity) / reference_pressure


def central_film_thickness(load_per_length: float, radius: float, E_star: float, viscosity: float,
                           mean_speed: float, alpha: float, gamma1: float = 1.0) -> float:
    """Central film thickness [mm] of a smooth EHL line contact carrying w/gamma1 with the
    modulus E'/gamma1 (Pan & Hamrock 1989, h_c/R = 2.922 W^-0.166 U^0.692 G^0.470, E' = 2 E*)."""
    E_prime = 2.0 * E_star / gamma1
    W = load_per_length / gamma1 / (E_prime * radius)
    U = viscosity * mean_speed / (E_prime * radius)
    G = alpha * E_prime
    return radius * 2.922 * W**-0.166 * U**0.692 * G**0.470


@dataclass(frozen=True)
class Asperities:
    """Summits of the composite surface: radius beta [mm], areal density eta [1/mm^2],
    contact modulus E* and hardness H [MPa], Poisson's ratio nu (ZMC, thesis eq. 2.2-2.4)."""

    radius: float
    density: float
    E_star: float
    hardness: float
    nu: float

    @property
    def pressure_factor(self) -> float:
        """K_v = 0.4645 + 0.3141 nu + 0.1943 nu^2 (thesis eq. 2.4)."""
        return 0.4645 + 0.3141 * self.nu + 0.1943 * self.nu**2

    @property
    def yield_interference(self) -> float:
        """First-yield interference w1 = (pi K_v H / (2 E*))^2 beta [mm] (ZMC)."""
        return (math.pi * self.pressure_factor * self.hardness / (2.0 * self.E_star)) ** 2 * self.radius

    def load_and_area(self, interference):
        """Load [N] and contact area [mm^2] of one summit at each interference w [mm] (w <= 0:
        none). Elastic (Hertz) below w1; ZMC elastic-plastic between w1 and 54 w1 (area and
        load blended, thesis eq. 2.2-2.3 with c_h = 1); fully plastic (A = 2 pi beta w, P = H A)."""
        w = np.maximum(np.asarray(interference, float), 0.0)
        beta, H = self.radius, self.hardness
        w1 = self.yield_interference
        w2 = PLASTIC_RATIO * w1
        area = np.where(w < w2, math.pi * beta * w, 2.0 * math.pi * beta * w)
        load = np.where(w < w2, 4.0 / 3.0 * self.E_star * math.sqrt(beta) * w**1.5, H * area)
        blend = (w >= w1) & (w < w2)
        if blend.any():
            we = w[blend]
            s = (we - w1) / (w2 - w1)
            a_ep = math.pi * beta * we * (1.0 - 2.0 * s**3 + 3.0 * s**2)
            mean = H - H * (1.0 - 2.0 / 3.0 * self.pressure_factor) * (math.log(w2) - np.log(we)) / math.log(w2 / w1)
            area[blend], load[blend] = a_ep, a_ep * mean
        return load, area


@dataclass
class HeightClasses:
    """Surface heights z [mm] above the mean plane in classes of probability `weight`
    (each class also a class of summits, GW's simplification)."""

    height: np.ndarray
    weight: np.ndarray

    @classmethod
    def gaussian(cls, rq: float, classes: int = 2400, span: float = 6.0) -> "HeightClasses":
        """Gaussian heights of standard deviation Rq on `classes` equal bins over +-span Rq:
        each class holds its bin's probability at the bin's conditional mean."""
        edges = np.linspace(-span, span, classes + 1)
        weight = np.diff(ndtr(edges))
        pdf = np.exp(-0.5 * edges**2) / math.sqrt(2.0 * math.pi)
        mean = (pdf[:-1] - pdf[1:]) / weight
        return cls(rq * mean, weight / weight.sum())

    def mean(self) -> float:
        return float(self.weight @ self.height)

    def ra(self) -> float:
        """Arithmetic mean deviation from the mean plane [mm]."""
        return float(self.weight @ np.abs(self.height - self.mean()))

    def rq(self) -> float:
        return float(np.sqrt(self.weight @ (self.height - self.mean()) ** 2))


@dataclass(frozen=True)
class LineContact:
    """Two rollers in rolling-sliding line contact, body 1 the rough, worn one."""

    force: float            # F_N [N]
    length: float           # contact length L [mm]
    radius: float           # reduced radius R1 R2/(R1 + R2) [mm]
    radius_1: float         # radius of the worn roller [mm]
    E_star: float           # contact modulus [MPa]
    velocity_1: float       # surface speeds [mm/s]
    velocity_2: float
    viscosity: float        # eta0 [MPa s]
    alpha: float            # pressure-viscosity coefficient [1/MPa]
    wear_rate: float        # k_D [mm^2/N]
    friction: float         # asperity friction coefficient [-]

    @property
    def load_per_length(self) -> float:
        return self.force / self.length

    @property
    def half_width(self) -> float:
        """Hertz half width b [mm] (also that of each JGP part)."""
        return hertz_line(self.load_per_length, self.radius, self.E_star, 0.0).half_width

    @property
    def nominal_area(self) -> float:
        return 2.0 * self.half_width * self.length

    @property
    def mean_speed(self) -> float:
        return 0.5 * (self.velocity_1 + self.velocity_2)

    def film(self, gamma1: float) -> float:
        return central_film_thickness(self.load_per_length, self.radius, self.E_star, self.viscosity,
                                      self.mean_speed, self.alpha, gamma1)

    def sliding_per_passage(self) -> float:
        """Sliding distance of a point of body 1 through the contact, 2 b |u1 - u2| / u1 [mm]."""
        return 2.0 * self.half_width * abs(self.velocity_1 - self.velocity_2) / self.velocity_1

    def passages_per_second(self) -> float:
        return self.velocity_1 / (2.0 * math.pi * self.radius_1)


@dataclass(frozen=True)
class Sharing:
    """One load-sharing solution: asperity share F_C/F_N, film thickness h [mm], asperity
    load per class [N per summit], real contact area [mm^2], summits in contact."""

    asperity_fraction: float
    film_thickness: float
    summit_load: np.ndarray
    summit_area: np.ndarray
    contact_area: float
    summits_in_contact: float


def asperity_force(contact: LineContact, asperities: Asperities, surface: HeightClasses, separation: float):
    """GW sum (eq. 2.21): F_C = eta A_n sum_j weight_j P(z_j - h) [N], with the per-summit loads
    and areas of every class."""
    load, area = asperities.load_and_area(surface.height - surface.mean() - separation)
    count = asperities.density * contact.nominal_area
    return count * float(surface.weight @ load), load, area


def share_load(contact: LineContact, asperities: Asperities, surface: HeightClasses) -> Sharing:
    """Solve F_C(h_c(gamma1)) = F_N (1 - 1/gamma1) for the asperity share f = 1/gamma2
    (eq. 2.18-2.20): f = 0 when the smooth film alone carries F_N, f = 1 (the dry contact)
    when the film carries less than 1e-15 of it."""
    def mismatch(f):
        return asperity_force(contact, asperities, surface, contact.film(1.0 / (1.0 - f)))[0] - f * contact.force

    upper = 1.0 - 1e-15
    if mismatch(0.0) <= 0.0:
        f, h = 0.0, contact.film(1.0)
    elif mismatch(upper) >= 0.0:
        # No film to speak of (gamma1 beyond 1e15): the dry contact, F_C(h) = F_N.
        f = 1.0
        h = brentq(lambda s: asperity_force(contact, asperities, surface, s)[0] - contact.force,
                   0.0, float(surface.height.max() - surface.mean()), xtol=1e-15, rtol=1e-13)
    else:
        f = brentq(mismatch, 0.0, upper, xtol=1e-14, rtol=1e-13)
        h = contact.film(1.0 / (1.0 - f))
    _, load, area = asperity_force(contact, asperities, surface, h)
    count = asperities.density * contact.nominal_area
    touching = load > 0
    return Sharing(f, h, load, area, count * float(surface.weight @ area),
                   count * float(surface.weight[touching].sum()))


def run_in(contact: LineContact, asperities: Asperities, surface: HeightClasses, duration: float,
           wear_cap: float) -> pd.DataFrame:
    """Running-in history to `duration` [s]; row 0 the fresh surfaces.

    Each step: load sharing on the current heights, then plastic flattening of the summits in
    contact to their first-yield interference and Archard wear over dt,
    dz_j = k_D p_j ds_passage (u1/(2 pi R1)) dt with the summit mean pressure p_j, no deeper
    than the film level (where the summit leaves the contact). The step dt is the one that
    wears the most-worn class at or below the highest summit of the contact by `wear_cap`
    times Rq of the fresh surface (explicit Euler on a falling rate). wear_depth_um is the
    largest height a summit class (at or below the highest summit) lost to wear,
    flattening_um the largest it lost to plastic flattening, worn_layer_um the worn volume
    per nominal area; Ra and Rq include both changes."""
    surface = HeightClasses(surface.height.copy(), surface.weight.copy())
    rq0, t = surface.rq(), 0.0
    worn_depth = np.zeros_like(surface.height)   # per class: height lost to wear
    flattened = np.zeros_like(surface.height)    # per class: height lost to plastic flattening
    present = classes_in_contact_reach(contact, asperities, surface)
    rate_factor = contact.wear_rate * contact.sliding_per_passage() * contact.passages_per_second()
    rows, worn_volume = [], 0.0
    while True:
        sharing = share_load(contact, asperities, surface)
        rows.append(history_row(contact, surface, sharing, t, worn_depth[present], flattened[present], worn_volume))
        if t >= duration * (1.0 - 1e-12):
            break
        interference = flatten_summits(surface, asperities, sharing, flattened)
        rate = rate_factor * summit_pressure(sharing)
        significant = present & (rate > 0)
        dt = duration - t if not significant.any() else min(wear_cap * rq0 / rate[significant].max(), duration - t)
        worn_volume += wear_summits(surface, asperities, interference, rate * dt, worn_depth)
        t += dt
    return history_frame(rows, contact)


def classes_in_contact_reach(contact: LineContact, asperities: Asperities, surface: HeightClasses) -> np.ndarray:
    """The height classes at or below the highest summit of the contact: at least one summit
    of the nominal area at their height or above."""
    count = asperities.density * contact.nominal_area
    return count * np.cumsum(surface.weight[::-1])[::-1] >= 1.0


def summit_pressure(sharing: Sharing) -> np.ndarray:
    """The mean pressure [MPa] on each class's summits in contact (0 out of contact)."""
    return np.divide(sharing.summit_load, sharing.summit_area, out=np.zeros_like(sharing.summit_area),
                     where=sharing.summit_area > 0)


def history_row(contact: LineContact, surface: HeightClasses, sharing: Sharing, t: float, worn_depth: np.ndarray,
                flattened: np.ndarray, worn_volume: float) -> dict:
    """One row of the running-in history at time t [s]: the load shares, the film thickness
    [um] and parameter h / Rq, Ra and Rq [um], the deepest wear and flattening [um] of the
    classes in reach (`worn_depth`, `flattened` [mm]), the worn layer [um] of `worn_volume`
    (per nominal area [mm]), the asperities' mean pressure [MPa], real contact area [mm^2]
    and count, and the friction coefficient of the asperity share."""
    return {
        "time_s": t, "asperity_load_fraction": sharing.asperity_fraction,
        "film_load_fraction": 1.0 - sharing.asperity_fraction,
        "film_thickness_um": 1e3 * sharing.film_thickness, "film_parameter": sharing.film_thickness / surface.rq(),
        "Ra_um": 1e3 * surface.ra(), "Rq_um": 1e3 * surface.rq(),
        "wear_depth_um": 1e3 * float(worn_depth.max(initial=0.0)),
        "worn_layer_um": 1e3 * worn_volume,
        "flattening_um": 1e3 * float(flattened.max(initial=0.0)),
        "mean_pressure_MPa": sharing.asperity_fraction * contact.force / sharing.contact_area
        if sharing.contact_area > 0 else 0.0,
        "contact_area_mm2": sharing.contact_area, "asperities_in_contact": sharing.summits_in_contact,
        "friction_coefficient": contact.friction * sharing.asperity_fraction,
    }


def flatten_summits(surface: HeightClasses, asperities: Asperities, sharing: Sharing,
                    flattened: np.ndarray) -> np.ndarray:
    """Plastic flattening: the summits keep no interference beyond the first-yield
    interference w1 (ZMC's elastic limit); lowers `surface` and adds to `flattened` [mm].
    Returns the interference of each class before the flattening [mm]."""
    interference = surface.height - surface.mean() - sharing.film_thickness
    plastic = np.maximum(interference - asperities.yield_interference, 0.0)
    surface.height -= plastic
    flattened += plastic
    return interference


def wear_summits(surface: HeightClasses, asperities: Asperities, interference: np.ndarray, depth: np.ndarray,
                 worn_depth: np.ndarray) -> float:
    """Archard wear of each class by `depth` [mm], at most down to the film level, where a
    summit leaves the contact; lowers `surface` (then recentres it on its mean plane) and adds
    to `worn_depth` [mm]. Returns the worn volume per nominal area [mm]."""
    worn = np.minimum(depth, np.clip(interference, 0.0, asperities.yield_interference))
    surface.height -= worn
    worn_depth += worn
    volume = float(surface.weight @ worn)
    surface.height -= surface.mean()
    return volume


def history_frame(rows: list[dict], contact: LineContact) -> pd.DataFrame:
    """The history table of the rows (history_row): numbered steps, the revolutions of the
    worn roller, the sliding distance [m], the normal force [N] and the wear rate of the
    worn layer [um/s]."""
    frame = pd.DataFrame(rows)
    frame.insert(0, "step", np.arange(len(frame)))
    revolutions = frame["time_s"] * contact.passages_per_second()
    frame.insert(2, "revolutions", revolutions)
    frame.insert(3, "sliding_distance_m", revolutions * contact.sliding_per_passage() / 1e3)
    frame.insert(4, "normal_force_N", contact.force)
    rate_um_per_s = np.gradient(frame["worn_layer_um"], frame["time_s"]) if len(frame) > 1 else np.zeros(1)
    frame["wear_rate_um_per_s"] = rate_um_per_s
    return frame


# --------------------------------------------------------------------------- scenarios

def model_of(case: dict, derived: dict) -> tuple[LineContact, Asperities, HeightClasses]:
    """The contact, asperities and fresh composite surface of a lubricated_running_in scenario."""
    g, m, lub, rough = case["geometry"], case["material"], case["lubricant"], case["roughness"]
    contact = LineContact(
        force=case["load"]["normal_force"], length=g["length"], radius=derived["reduced_radius"],
        radius_1=g["radius"], E_star=derived["contact_modulus"], velocity_1=case["motion"]["velocity_1"],
        velocity_2=case["motion"]["velocity_2"], viscosity=lub["viscosity"],
        alpha=roelands_alpha(lub["viscosity"], lub["pressure_viscosity_index"], lub["roelands_reference_pressure"],
                             lub["roelands_limit_viscosity"]),
        wear_rate=case["wear"]["specific_wear_rate"], friction=case.get("friction", 0.0))
    asperities = Asperities(rough["summit_radius"], rough["summit_density"], derived["contact_modulus"],
                            m["hardness"], m["nu"])
    surface = HeightClasses.gaussian(derived["composite_rq"], case["solver"]["height_classes"])
    return contact, asperities, surface


def history(case: dict, derived: dict) -> pd.DataFrame:
    contact, asperities, surface = model_of(case, derived)
    return run_in(contact, asperities, surface, case["motion"]["duration"], case["solver"]["wear_step_fraction"])


#: Assumptions whose effect on the initial asperity share is reported (factor 1/2 and 2).
SENSITIVITY_KEYS = ("material.hardness", "roughness.summit_radius", "roughness.summit_density",
                    "geometry.length", "lubricant.roelands_reference_pressure", "lubricant.viscosity")


def initial_share(contact: LineContact, asperities: Asperities, surface: HeightClasses) -> float:
    return share_load(contact, asperities, surface).asperity_fraction


def sensitivity(case: dict, derived: dict, factors=(0.5, 2.0)) -> pd.DataFrame:
    """Initial asperity share with each stated assumption scaled by each factor."""
    contact, asperities, surface = model_of(case, derived)
    base = initial_share(contact, asperities, surface)
    lub = case["lubricant"]
    rows = []
    for key in SENSITIVITY_KEYS:
        for factor in factors:
            c, a = contact, asperities
            if key == "material.hardness":
                a = replace(asperities, hardness=asperities.hardness * factor)
            elif key == "roughness.summit_radius":
                a = replace(asperities, radius=asperities.radius * factor)
            elif key == "roughness.summit_density":
                a = replace(asperities, density=asperities.density * factor)
            elif key == "geometry.length":
                c = replace(contact, length=contact.length * factor)
            else:
                p_R, eta = lub["roelands_reference_pressure"], lub["viscosity"]
                if key.endswith("pressure"):
                    p_R *= factor
                else:
                    eta *= factor
                c = replace(contact, viscosity=eta, alpha=roelands_alpha(
                    eta, lub["pressure_viscosity_index"], p_R, lub["roelands_limit_viscosity"]))
            rows.append({"key": key, "factor": factor, "initial_asperity_load_fraction": initial_share(c, a, surface),
                         "baseline": base})
    return pd.DataFrame(rows)
