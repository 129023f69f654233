"""Real-time software-in-the-loop run: the paper's 1 kHz dSPACE check (Sec. 5.1, Fig. 14), without a bench.

Two processes, started by ``nsamt-mj hil`` (``multiprocessing``, spawn) or one at a time (``--role``), in either
order:

- the controller process (:mod:`~nsamt_mj.hil.controller`) steps the offline run's own controller object
  (:class:`~nsamt_mj.track.TrackingController`, or a shift's TCU :class:`~nsamt_mj.controllers.tcu.Tcu`, built by
  :func:`~nsamt_mj.hil.job.make_controller`) once per tick on what the plant sent for its tick: the sensor models'
  readings, as offline (the exact sensors for a loop without sensor models);
- the plant process (:mod:`~nsamt_mj.hil.plant`) runs the offline closed loop (:class:`~nsamt_mj.sim.ClosedLoop`,
  a batch of one) with the same environment, sensor models and initial state, paced in wall-clock time, and logs
  the columns of the comparison (:mod:`~nsamt_mj.hil.trace_log`); the tracking job's plant steps the tracking model
  without what only tooth contact uses (:mod:`~nsamt_mj.hil.tracking_plant`, the same steps bit for bit).

Both tick on absolute deadlines (:mod:`~nsamt_mj.hil.clock`) of period T/f, T = 1 ms of simulated time and f the
real-time factor (1 when the plant can hold real time; else the fastest pace it can hold, measured by replaying the
offline run's controls). The controller's ticks sit half a period after the plant's. At its tick k the plant sends
the measurements of t_k and applies the newest command: on time, the answer to tick k−1 (the bench's one tick of
computation delay). Packets (:mod:`~nsamt_mj.hil.protocol`) are fixed-layout UDP datagrams on 127.0.0.1 with
sequence numbers and kernel receive stamps. Late, lost and stale packets, deadline misses, jitter and round trips
are counted and reported, never fatal; a peer that does not appear or goes silent is a :class:`HilError` after a
timeout; a stop packet (also on Ctrl-C) ends the other side.

The run is compared with the offline one (:mod:`~nsamt_mj.hil.compare`): sleeve position overlaid (Fig. 14), the
lag as the best time shift, the difference with and without it, and the job's metrics side by side.
"""

from nsamt_mj.hil.protocol import HilError

__all__ = ["HilError"]
