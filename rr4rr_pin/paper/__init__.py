"""The paper's reproduction: printed values, errata, studies, plots, results and the report."""
