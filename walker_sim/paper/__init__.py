"""The paper's LIPM experiment, its report and plots."""
