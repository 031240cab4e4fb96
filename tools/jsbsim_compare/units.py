"""Unit conversions between JSBSim's English units and SI (exact definitions)."""

FT = 0.3048  # m per ft (international foot)
IN = 0.0254  # m per inch
LB = 0.45359237  # kg per pound (mass)
LBF = 4.4482216152605  # N per lbf (1 lb avoirdupois x standard gravity 9.80665 m/s^2)
LBFFT = LBF * FT  # N m per lbf ft
SLUG = LBF / FT  # kg per slug (lbf s^2/ft)
SLUGFT3 = SLUG / FT**3  # kg/m^3 per slug/ft^3
PSF = LBF / FT**2  # Pa per lbf/ft^2
KT = 1852.0 / 3600.0  # m/s per knot
RANKINE = 5.0 / 9.0  # K per degree Rankine
