"""The controller as it runs on the vehicle (issue 16): sampled-data observers and controllers, sensor and
actuator models, and the deployable C export.

  spec.py      the hardware as data: rate, observer discretisation, sensors, servos (--hardware FILE.toml)
  discrete.py  one sample of observer + feedback law as a CasADi function; the sampled loop's stability
  sensors.py   noise (numpy, seeded), bias, quantisation, delay
  servo.py     the wing servos: first-order lag, rate limit, position limit
  sampled.py   the sampled-data closed loop, compiled (simulate_sampled)
  export.py    the controller as one C99 file and header, and its verification against the simulation
"""
