"""The MIL-F-8785C class (§3.1.1) of each fixed-wing model of JSBSim's fleet, for the Levels of
its modes at cruise (flight phase Category B). A JSBSim file names no class: this is the
harness's judgement from what each model is, by the specification's own definitions:

- I, small light airplanes (light utility, primary trainer, light observation; roughly
  under 12,000 lb): the light single and twin pistons, the primary trainers, the gliders;
- II, medium weight, low-to-medium manoeuvrability (light and medium transports, heavy utility,
  assault transport, tactical bomber);
- III, large heavy, low-to-medium manoeuvrability (heavy transports and bombers);
- IV, high manoeuvrability (fighters, attack, trainers for Class IV).

Models the specification does not cover (the Shuttle orbiter gliding home) have no class.
"""

CLASSES = {
    # Class I: light pistons, primary trainers, gliders, the early airplanes.
    **dict.fromkeys(["c172p", "c172r", "c172x", "c182", "c310", "pa28", "J3Cub", "L17", "dr1",
                     "Camel", "wrightFlyer1903", "pogo-jsbsim", "Pterosaur", "DHC6", "T37",
                     "t6texan2", "pc7", "SGS", "minisgs", "sgs126", "sgs233"], "I"),
    # Class II: medium transports and business jets, the assault transport, the flying boat of
    # 40,000 lb.
    **dict.fromkeys(["737", "A320", "fokker100", "fokker50", "L410", "global5000", "C130",
                     "Short_S23"], "II"),
    # Class III: heavy transports and bombers.
    **dict.fromkeys(["787-8", "B747", "MD11", "Concorde", "Boeing314", "B17", "XB-70"], "III"),
    # Class IV: fighters, attack airplanes, the advanced trainer, armed observation.
    **dict.fromkeys(["A4", "F4N", "F80C", "f104", "f15", "f16", "f22", "T38", "p51d", "OV10"],
                    "IV"),
}


def flying_class(name):
    """The class of fleet model `name` ("I" .. "IV"), or None where MIL-F-8785C has none."""
    return CLASSES.get(name)
