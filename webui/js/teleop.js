// Teleop: an on-screen stick; while it is held, velocity commands go out at 5 Hz. The server
// stops the robot when they stop coming (a dead man's switch), so a dropped tablet is safe.
export function attachTeleop(element, stick, send) {
  let active = null;
  let timer = null;
  let command = { linear: 0, angular: 0 };
  const radius = () => element.clientWidth / 2;
  const update = (e) => {
    const box = element.getBoundingClientRect();
    let dx = e.clientX - box.left - radius();
    let dy = e.clientY - box.top - radius();
    const length = Math.hypot(dx, dy);
    const max = radius() - 25;
    if (length > max) {
      dx *= max / length;
      dy *= max / length;
    }
    stick.style.left = `${radius() - 25 + dx}px`;
    stick.style.top = `${radius() - 25 + dy}px`;
    command = { linear: (-0.6 * dy) / max, angular: (-1.2 * dx) / max };
  };
  element.addEventListener('pointerdown', (e) => {
    active = e.pointerId;
    element.setPointerCapture(e.pointerId);
    update(e);
    send({ type: 'teleop', ...command });
    timer = setInterval(() => send({ type: 'teleop', ...command }), 200);
  });
  element.addEventListener('pointermove', (e) => {
    if (e.pointerId === active) update(e);
  });
  const release = (e) => {
    if (e.pointerId !== active) return;
    active = null;
    clearInterval(timer);
    send({ type: 'teleop', linear: 0, angular: 0 });
    stick.style.left = `${radius() - 25}px`;
    stick.style.top = `${radius() - 25}px`;
  };
  element.addEventListener('pointerup', release);
  element.addEventListener('pointercancel', release);
}
