"""Independent reference for the engine: the same ODE (eqs. 1-7) solved by scipy's DOP853
(rtol 1e-12, atol 1e-14) with event location on du1/dt - du2/dt (and, for the ideal clutch, on the
contact force), run period by period to steady state (change below 1e-11).

Usage: python3 scipy_reference.py penalty|clutch 0.1,0.5,1,3 ['{"mu": 2}'] > out.jsonl
Its output at the paper's parameters is kept in scipy.json and checked by independent_reference.rs;
it needs numpy and scipy, which the Rust tests do not.
"""
import numpy as np, sys, json, time
from scipy.integrate import solve_ivp
P=dict(mu=2.,h1=.1,h2=.1,n1=1.,a=.5,f2=.001,lam=100.)
def run(omega, model='penalty', p=P, y0=(0,0,0.05,0.15), rtol=1e-12, atol=1e-14, tolss=1e-11, maxper=3000):
    mu,h1,h2,n1,a,f2,lam=[p[k] for k in ('mu','h1','h2','n1','a','f2','lam')]
    T=2*np.pi/omega
    # y = u1,u2,v1,v2, I_vsin, I_v1sq, I_v2sq, I_wsq
    def rhs_pen(s):
        def f(t,y):
            u1,u2,v1,v2=y[:4]; w=v1-v2
            c=lam*w if s else 0.0
            a1=a*np.sin(omega*t)-h1*v1-n1*n1*u1-c
            a2=(f2-h2*v2+c)/mu
            return [v1,v2,a1,a2,v1*np.sin(omega*t),v1*v1,v2*v2,(w*w if s else 0.0)]
        return f
    def rhs_lock(t,y):
        u1,u2,v1,v2=y[:4]
        acc=(a*np.sin(omega*t)-h1*v1-n1*n1*u1+f2-h2*v1)/(1+mu)
        return [v1,v1,acc,acc,v1*np.sin(omega*t),v1*v1,v1*v1,0.0]
    def free_acc(t,y):
        u1,u2,v1,v2=y[:4]
        return a*np.sin(omega*t)-h1*v1-n1*n1*u1, (f2-h2*v2)/mu
    def N(t,y):
        u1,u2,v1,v2=y[:4]
        acc=(a*np.sin(omega*t)-h1*v1-n1*n1*u1+f2-h2*v1)/(1+mu)
        return mu*acc+h2*v1-f2
    y=np.array(list(y0)+[0,0,0,0],float)
    t=0.0
    if model=='penalty':
        s = y[2]>y[3]
    else:
        s = y[2]>y[3]
        if s:
            v=(y[2]+mu*y[3])/(1+mu); y[2]=y[3]=v
            if N(0,y)<0: s=False
    prev=None; nev=0
    for k in range(maxper):
        t0=k*T; t1=(k+1)*T
        ys=y.copy(); ys[4:]=0; y=ys
        start=y.copy(); t=t0
        while t<t1-1e-15*T:
            if model=='penalty':
                f=rhs_pen(s)
                ev=lambda tt,yy: yy[2]-yy[3]
                ev.terminal=True; ev.direction = -1 if s else 1
            else:
                if s:
                    f=rhs_lock; ev=lambda tt,yy: N(tt,yy); ev.terminal=True; ev.direction=-1
                else:
                    f=rhs_pen(False); ev=lambda tt,yy: yy[2]-yy[3]; ev.terminal=True; ev.direction=1
            sol=solve_ivp(f,(t,t1),y,method='DOP853',rtol=rtol,atol=atol,events=ev,dense_output=False)
            y=sol.y[:,-1].copy(); tn=sol.t[-1]
            if sol.status==1 and tn<t1:
                nev+=1
                y=sol.y_events[0][0].copy(); tn=sol.t_events[0][0]
                if model=='penalty':
                    a1f,a2f=free_acc(tn,y); s = (a1f-a2f)>0
                    # guard: if nothing changes (grazing) force flip
                    if tn-t<1e-12: s = not s
                else:
                    if s: s=False
                    else:
                        y[3]=y[2]; s = N(tn,y)>=0
                        if not s: pass
                if abs(tn - t) < 1e-13 and nev>1e6: break
            t=tn
        per=np.array([y[0],y[2],y[3]]); 
        if prev is not None:
            rms1=np.sqrt(y[5]/T); rms2=np.sqrt(y[6]/T)
            sc=np.array([rms1/omega,rms1,rms2])
            ch=np.max(np.abs(per-prev)/sc)
            if ch<tolss: break
        prev=per
    mv2=(y[1]-start[1])/T
    An=f2*(y[1]-start[1]); Av=a*y[4]
    diss=h1*y[5]+h2*y[6]+lam*y[7]*(model=='penalty')
    return dict(omega=omega,mean_v2=mv2,a_n=An,a_v=Av,eta=An/Av,resid=(Av+An-diss)/(abs(Av)+abs(An)),periods=k+1,events=nev)
if __name__=='__main__':
    model=sys.argv[1]; oms=[float(x) for x in sys.argv[2].split(',')]
    extra=json.loads(sys.argv[3]) if len(sys.argv)>3 else {}
    p=dict(P); p.update(extra)
    out=[]
    for om in oms:
        t0=time.time(); r=run(om,model,p); r['sec']=time.time()-t0; out.append(r); print(json.dumps(r),flush=True)
