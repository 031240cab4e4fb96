"""flightsim.sweep against `flightsim sweep --json`: locally and on a 2-worker Dask cluster."""

import pytest

import flightsim
from conftest import DATA, assert_json_equal, cli_json

B747 = DATA / "b747-cruise.yaml"
# Two altitudes by three speeds, one of them (sea level, 260 m/s) without a trim: an error point.
ALTITUDES, SPEEDS = [0.0, 6000.0], [200.0, 230.0, 260.0]


def expected_points():
    return cli_json("sweep", B747, "--altitude", "0:6000:6000", "--speed", "200:260:30")["points"]


def test_the_local_sweep_equals_the_cli_json():
    points = flightsim.sweep(B747, altitude=ALTITUDES, speed=SPEEDS)
    expected = expected_points()
    assert any("error" in p for p in expected)  # the grid has a point without trim
    assert_json_equal(points, expected)


def test_a_mach_sweep_at_the_file_altitude_equals_the_cli_json():
    expected = cli_json("sweep", B747, "--mach", "0.6:0.8:0.1")["points"]
    assert_json_equal(flightsim.sweep(B747, mach=[0.6, 0.7, 0.8]), expected)


CESSNA = DATA / "cessna172.yaml"
# Glides and loadings at every point: the Python keywords and the CLI's flags.
FLIGHTS = [
    ({"glide": True}, ["--glide"]),
    ({"throttle": 0.2, "mass": 900.0}, ["--throttle", "0.2", "--mass", "900"]),
    ({"cg": "30%"}, ["--cg", "30%"]),
    ({"cg": -0.1, "mass": 1200.0}, ["--cg", "-0.1", "--mass", "1200"]),
]


def expected_flight_points(flags):
    return cli_json("sweep", CESSNA, "--altitude", "0:2000:2000", "--speed", "45:55:10",
                    *flags)["points"]


@pytest.mark.parametrize("keywords,flags", FLIGHTS, ids=["".join(f) for _, f in FLIGHTS])
def test_a_sweep_of_glides_or_at_a_loading_equals_the_cli_json(keywords, flags):
    points = flightsim.sweep(CESSNA, altitude=[0.0, 2000.0], speed=[45.0, 55.0], **keywords)
    assert_json_equal(points, expected_flight_points(flags))


def test_the_aircraft_without_engines_sweeps_glides():
    expected = cli_json("sweep", DATA / "ask21.yaml", "--altitude", "0:1000:1000", "--speed",
                        "25:30:5")["points"]
    points = flightsim.sweep(DATA / "ask21.yaml", altitude=[0.0, 1000.0], speed=[25.0, 30.0])
    assert all(p["condition"]["gamma"] < 0 for p in points)
    assert_json_equal(points, expected)


# Grids over the loading: the Python lists (and arrays) and the CLI's START:STOP:STEP ranges.
# The cg grid at 15 to 40 %MAC reaches past the Cessna's neutral point (38.6 %), where the short
# period splits into real roots and a Level worse than 1 appears; the 2 m grid point is one
# the aircraft refuses (a point's error, not the sweep's).
LOADING_GRIDS = [
    ({"mass": [900.0, 1050.0, 1200.0]}, ["--mass", "900:1200:150"]),
    ({"cg": ["15%", "40%"]}, ["--cg", "15:40:25%MAC"]),
    ({"mass": 1000.0, "cg": [-0.1, 1.0, 2.1]}, ["--mass", "1000", "--cg", "-0.1:2.1:1.1"]),
]


@pytest.mark.parametrize("keywords,flags", LOADING_GRIDS,
                         ids=[" ".join(f) for _, f in LOADING_GRIDS])
def test_a_sweep_over_mass_and_cg_grids_equals_the_cli_json(keywords, flags):
    expected = cli_json("sweep", CESSNA, "--speed", "45:55:10", *flags)["points"]
    for p in expected:  # a point's error names the keyword where the command line its flag
        if "error" in p:
            p["error"] = p["error"].replace("--cg", "cg")
    points = flightsim.sweep(CESSNA, speed=[45.0, 55.0], **keywords)
    assert_json_equal(points, expected)
    assert all("static_margin" in p for p in points if "error" not in p)
    assert all("handling_qualities" in p for p in points if "error" not in p)


def test_a_mass_grid_as_a_numpy_array_by_a_cg_grid_is_the_cli_grid_in_its_order():
    np = pytest.importorskip("numpy")
    expected = cli_json("sweep", CESSNA, "--mass", "900:1100:200", "--cg", "20:30:10%MAC")
    points = flightsim.sweep(CESSNA, mass=np.array([900.0, 1100.0]), cg=("20%", "30%"))
    assert [(p["mass"], p["cg_mac"]) for p in points] == [
        (900.0, 0.2), (900.0, 0.3), (1100.0, 0.2), (1100.0, 0.3)]
    assert_json_equal(points, expected["points"])
    # The levels per point: the worst Level is 1 ahead of the neutral point at these loadings.
    assert all(v["level"] == 1 for p in points for v in p["handling_qualities"]["verdicts"]
               if v["criterion"].startswith("short_period"))


def test_a_cg_grid_mixing_metres_and_percentages_is_an_input_error():
    with pytest.raises(flightsim.InputError, match="^cg: a grid is in metres or in percentages"):
        flightsim.sweep(CESSNA, speed=[50.0], cg=[0.1, "25%"])


def test_bad_sweeps_are_input_errors():
    with pytest.raises(flightsim.InputError, match="speed"):
        flightsim.sweep(B747, altitude=[0.0], speed=[200.0], mach=[0.6])
    with pytest.raises(flightsim.InputError):
        flightsim.sweep(DATA / "b747-derivatives.yaml", altitude=[0.0], speed=[200.0])
    with pytest.raises(flightsim.InputError, match="^cg must be within"):
        flightsim.sweep(CESSNA, altitude=[0.0], speed=[50.0], cg=2.0)


def test_the_dask_sweep_equals_the_cli_json_in_grid_order():
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        points = flightsim.sweep(B747, altitude=ALTITUDES, speed=SPEEDS, client=client)
        keywords, flags = FLIGHTS[1]
        flight = flightsim.sweep(CESSNA, altitude=[0.0, 2000.0], speed=[45.0, 55.0],
                                 client=client, **keywords)
        # One altitude, one speed: the grid chunked along its mass axis, one mass (and the
        # whole cg axis) a chunk.
        grid = flightsim.sweep(CESSNA, speed=[45.0], mass=[900.0, 1100.0], cg=["20%", "30%"],
                               client=client)
    assert_json_equal(points, expected_points())
    # The glide and loading keywords reach the workers.
    assert_json_equal(flight, expected_flight_points(flags))
    assert_json_equal(grid, cli_json("sweep", CESSNA, "--speed", "45", "--mass", "900:1100:200",
                                     "--cg", "20:30:10%MAC")["points"])

