// Reading and classifying the pixels the viewer draws.

// The WebGL canvas's pixels (the viewer keeps its drawing buffer), copied through a 2D
// canvas so that overlays such as the legend are not part of them.
export async function readCanvas(page) {
  const { width, height, base64 } = await page.evaluate(() => {
    const view = document.getElementById('view');
    const copy = document.createElement('canvas');
    copy.width = view.width;
    copy.height = view.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(view, 0, 0);
    const bytes = ctx.getImageData(0, 0, copy.width, copy.height).data;
    let text = '';
    for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return { width: copy.width, height: copy.height, base64: btoa(text) };
  });
  const data = Buffer.from(base64, 'base64');
  return {
    width,
    height,
    data,
    at(x, y) {
      const i = 4 * (y * width + x);
      return [data[i], data[i + 1], data[i + 2]];
    },
  };
}

// Pixels that show the object rather than the background: those whose whole
// (2 margin + 1)-square neighbourhood differs from the background, so that edges, where
// antialiasing mixes the two, are left out. Every `stride`-th pixel in each direction.
export function objectPixels(image, background, margin, stride = 2) {
  const isBackground = new Uint8Array(image.width * image.height);
  for (let y = 0; y < image.height; y++) {
    for (let x = 0; x < image.width; x++) {
      const [r, g, b] = image.at(x, y);
      const d = Math.max(Math.abs(r - background[0]), Math.abs(g - background[1]), Math.abs(b - background[2]));
      isBackground[y * image.width + x] = d <= 8 ? 1 : 0;
    }
  }
  const pixels = [];
  for (let y = margin; y < image.height - margin; y += stride) {
    for (let x = margin; x < image.width - margin; x += stride) {
      let inside = true;
      for (let dy = -margin; dy <= margin && inside; dy++) {
        for (let dx = -margin; dx <= margin && inside; dx++) {
          if (isBackground[(y + dy) * image.width + x + dx]) inside = false;
        }
      }
      if (inside) pixels.push({ x, y, rgb: image.at(x, y) });
    }
  }
  return pixels;
}

// The largest channel difference between a colour and the nearest colour of a ramp.
export function distanceToRamp(rgb, colours) {
  let best = Infinity;
  for (const c of colours) {
    const d = Math.max(Math.abs(rgb[0] - c[0]), Math.abs(rgb[1] - c[1]), Math.abs(rgb[2] - c[2]));
    if (d < best) best = d;
  }
  return best;
}

// The index of the ramp colour nearest to a colour.
export function nearestOnRamp(rgb, colours) {
  let best = Infinity;
  let index = 0;
  colours.forEach((c, i) => {
    const d = Math.max(Math.abs(rgb[0] - c[0]), Math.abs(rgb[1] - c[1]), Math.abs(rgb[2] - c[2]));
    if (d < best) {
      best = d;
      index = i;
    }
  });
  return index;
}
