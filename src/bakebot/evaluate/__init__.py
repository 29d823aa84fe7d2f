"""Evaluation: every experiment that scores the system, each a library function.

* :mod:`~bakebot.evaluate.grounding`: the grounding model's scores on a labelled corpus;
* :mod:`~bakebot.evaluate.protocol`: the paper's random splits, learning curves, k-fold
  cross-validation and the data curve, each trained model a cached job;
* :mod:`~bakebot.evaluate.segmentation` and :mod:`~bakebot.evaluate.ids`: sentence
  splitting and ingredient ids against the corpus;
* :mod:`~bakebot.evaluate.trials`: repeated runs of one recipe on the simulated robot;
* :mod:`~bakebot.evaluate.parse_bench` and :mod:`~bakebot.evaluate.planner_bench`: timings;
* :mod:`~bakebot.evaluate.experiments`: the paper's section 5 in one run.

Nothing below this package imports it: it scores the language model, the planner and the
executor from outside.
"""
