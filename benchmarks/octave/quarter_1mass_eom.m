function zdot = quarter_1mass_eom(t, z, g, m, K, c)
  % Session 2, Task 2.1: one mass on the sine road y = 0.1 sin(pi t).
  y = 0.1*sin(pi*t);
  ydot = 0.1*pi*cos(pi*t);
  zdot = [z(2); -g - (K/m)*(z(1) - y) - (c/m)*(z(2) - ydot)];
end
