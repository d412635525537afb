function zdot = pendulum_eom(t, z, g, L, b, m)
  % Session 1, Task 1: the damped pendulum, z = [theta; thetadot].
  zdot = [z(2); -(g/L)*sin(z(1)) - (b/(m*L^2))*z(2)];
end
