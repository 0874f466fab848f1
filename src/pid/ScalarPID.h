// A single-input PID controller with a cap on the integral term's contribution and on the
// output, as the marine controllers (pMarinePIDV22) configure them.
#pragma once

struct PIDGains {
  double kp = 0;
  double ki = 0;
  double kd = 0;
  double integral_limit = 0;  // |ki * integral| never exceeds it (0 disables the integral)
  double output_limit = 100;  // |output| never exceeds it
};

class ScalarPID {
 public:
  void setGains(const PIDGains& g) { m_gains = g; }
  const PIDGains& gains() const { return m_gains; }

  // One update with the current error over dt seconds (dt <= 0: no integral or derivative
  // contribution this time).
  double run(double error, double dt);
  void reset();

  double integral() const { return m_integral; }

 private:
  PIDGains m_gains;
  double m_integral = 0;
  double m_prev_error = 0;
  bool m_have_prev = false;
};
