# QoS profiles of the multi-process transport tests (dds_probe --qos-file this --profile X).
profiles:
  # Exchanges: reliable + transient local, so no sample is missed whatever the discovery order.
  exchange: {reliability: reliable, durability: transient_local, history: keep_last, depth: 16}
  # Late joiner: only the last tube is kept for a reader that arrives later.
  last_tube: {reliability: reliable, durability: transient_local, history: keep_last, depth: 1}
  # Deadline 20 ms, offered by the writer and requested by the reader. Transient local: the
  # writer may finish before the reader has matched it (discovery is not symmetric in time),
  # and a volatile reader would then get nothing at all (measured, Fast DDS -> Cyclone).
  deadline: {reliability: reliable, durability: transient_local, depth: 100, deadline: 20 ms}
  # Asks for a deadline that "reliable" (below) does not offer; otherwise compatible with it.
  deadline_volatile: {reliability: reliable, durability: volatile, depth: 10, deadline: 20 ms}
  # Incompatible pairs: a best-effort writer vs a reliable reader; no deadline vs a deadline.
  best_effort: {reliability: best_effort, durability: volatile, depth: 10}
  reliable: {reliability: reliable, durability: volatile, depth: 10}
  # A dead peer is noticed within the lease.
  lease: {reliability: reliable, durability: transient_local, depth: 16, liveliness: automatic,
          lease: 200 ms}
