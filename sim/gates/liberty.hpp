// A Liberty (.lib) reader for what the gate engine and the energy estimate need of a standard-cell
// library: per cell its area, leakage, pins (direction, capacitance, Boolean function), its
// flip-flop group and its output pins' internal energy tables. Enough of the format for the OSU
// libraries of qflow-tech-osu018; groups and attributes it does not use are read and ignored.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace brdf::sim::gates {

/// One NLDM table: values[i][j] at index_1[i], index_2[j] (a 1-D table has one row).
struct Table {
  std::vector<double> index_1, index_2;
  std::vector<std::vector<double>> values;
  /// Bilinear interpolation, clamped to the table's edges (x along index_1, y along index_2).
  double at(double x, double y) const;
};

struct Pin {
  std::string direction;   ///< "input" or "output"
  double capacitance = 0;  ///< pF
  std::string function;    ///< outputs: the Boolean expression of the inputs (or the ff's state)
  /// Outputs: energy per rising and per falling output transition (pJ, the library's unit), by
  /// total output load (pF) and input transition (ns), one table per related input pin.
  std::vector<Table> rise_energy, fall_energy;
};

/// A cell's `ff (IQ, IQN) { ... }` group: state IQ, its complement IQN.
struct FlipFlop {
  std::string iq, iqn, next_state, clocked_on, clear, preset;
};

struct Cell {
  std::string name;
  double area = 0;     ///< um^2
  double leakage = 0;  ///< the library's leakage power unit
  std::map<std::string, Pin> pins;
  bool has_ff = false;
  FlipFlop ff;
};

struct Library {
  std::string name;
  double voltage = 0;  ///< nom_voltage
  std::map<std::string, Cell> cells;
  /// The cell named `type`; throws std::runtime_error naming it when the library has none.
  const Cell& cell(const std::string& type) const;
};

/// Parses Liberty text; throws std::runtime_error with the line of a syntax error.
Library parse_liberty(const std::string& text);

}  // namespace brdf::sim::gates
