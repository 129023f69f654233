"""Real-time software-in-the-loop run (the paper's 1 kHz dSPACE check, Sec. 5.1, Fig. 14, without a bench).

The controller process runs the offline closed loop's controller objects at a fixed 1 kHz wall-clock rate; the
plant process runs the same MuJoCo closed loop (a batch of one) paced in real time, or at the real-time factor it can
hold; they talk over loopback UDP with fixed-layout packets (:mod:`~nsamt_mj.hil.protocol`). The run is compared
with the offline run of the same job (:mod:`~nsamt_mj.hil.compare`). Entry point: ``nsamt-mj hil``
(:mod:`~nsamt_mj.hil.cli`).
"""
