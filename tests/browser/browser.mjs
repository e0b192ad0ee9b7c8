// Shared by the browser tests: Debian's chromium driven headless by playwright-core, started
// with the flags this machine needs (no sandbox as root, no GPU, no background networking: the
// network is closed). Exit code 77 means "skipped" to ctest (SKIP_RETURN_CODE).
import { existsSync, readFileSync } from 'node:fs';
import { spawn } from 'node:child_process';

export const SKIP = 77;

export function skip(reason) {
  console.log('SKIP: ' + reason);
  process.exit(SKIP);
}

export function fail(message) {
  console.error('FAIL: ' + message);
  process.exitCode = 1;
}

export function check(condition, message) {
  if (condition) console.log('ok: ' + message);
  else fail(message);
  return condition;
}

export function argument(name, fallback) {
  const index = process.argv.indexOf('--' + name);
  return index >= 0 ? process.argv[index + 1] : fallback;
}

export async function launch() {
  const executablePath = process.env.LASERSLAM_CHROMIUM || '/usr/bin/chromium';
  if (!existsSync(executablePath)) skip('no chromium at ' + executablePath + ' (scripts/install-deps installs it)');
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch (error) {
    skip('playwright-core is not installed (scripts/install-browser-deps runs npm ci): ' + error.message);
  }
  return chromium.launch({
    executablePath,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--disable-dev-shm-usage'],
  });
}

// A page that records console errors and uncaught exceptions.
export async function openPage(browser, viewport) {
  const page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
  const errors = [];
  page.on('console', (message) => { if (message.type() === 'error') errors.push(message.text()); });
  page.on('pageerror', (error) => errors.push(String(error)));
  return { page, errors };
}

export function run(command, args, options = {}) {
  return new Promise((resolve, reject) => {
    const child = spawn(command, args, { stdio: ['ignore', 'pipe', 'pipe'], ...options });
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (d) => { stdout += d; });
    child.stderr.on('data', (d) => { stderr += d; });
    child.on('error', reject);
    child.on('close', (code) => (code === 0 ? resolve({ stdout, stderr }) : reject(new Error(command + ' ' + args.join(' ') + ' exited ' + code + ': ' + stderr))));
  });
}

// map.pgm (binary P5) as {width, height, pixels}.
export function readPgm(path) {
  const data = readFileSync(path);
  let offset = 0;
  const tokens = [];
  while (tokens.length < 4) {
    while (/\s/.test(String.fromCharCode(data[offset]))) offset += 1;
    if (data[offset] === 0x23) { while (data[offset] !== 0x0a) offset += 1; continue; }
    let token = '';
    while (!/\s/.test(String.fromCharCode(data[offset]))) token += String.fromCharCode(data[offset++]);
    tokens.push(token);
  }
  offset += 1;
  if (tokens[0] !== 'P5') throw new Error(path + ': not a binary PGM');
  const width = Number(tokens[1]);
  const height = Number(tokens[2]);
  return { width, height, pixels: data.subarray(offset, offset + width * height) };
}

// map.yaml's resolution and origin.
export function readMapYaml(path) {
  const text = readFileSync(path, 'utf8');
  const resolution = Number(/resolution:\s*([-0-9.eE+]+)/.exec(text)[1]);
  const origin = /origin:\s*\[\s*([-0-9.eE+]+)\s*,\s*([-0-9.eE+]+)/.exec(text);
  return { resolution, originX: Number(origin[1]), originY: Number(origin[2]) };
}

export function tumPoses(path) {
  return readFileSync(path, 'utf8').split('\n').filter((line) => line.trim() && !line.startsWith('#')).length;
}
