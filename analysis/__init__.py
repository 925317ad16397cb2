"""Tables and summaries made from engine outputs: soil-bin packing, run summaries."""
