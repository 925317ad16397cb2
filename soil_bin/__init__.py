"""The soil bin: fill a bed, correct its density, measure it, render a pass of the tool."""
